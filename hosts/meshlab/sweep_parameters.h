// The filters' rich parameters (what a MeshLab user sets) and their translation into Linea's sweep and pattern structs.
#pragma once

#include <common/filter_parameter/rich_parameter_list.h>
#include <common/meshmodel.h>

#include <linea/linea.h>

#include <QStringList>

#include <vector>

namespace linea_meshlab {

// Declares the feature's parameters: the section layer, class, behaviour,
// k/k0/k1, portions, alpha, section kind, width/height scaling, direction,
// insertion level, crease and refine levels.
void add_sweep_parameters(MeshDocument& document, RichParameterList* list);

// Declares a generated pattern's parameters: kind, count, step, axis and angle.
void add_pattern_parameters(RichParameterList* list);

// The feature read from the parameters; `portions` owns what params.portions points to.
struct SweepRequest {
  linea_sweep_params params{};
  std::vector<linea_portion> portions;
  bool reverse = false;
  int refine_levels = 0;
  MeshModel* section_layer = nullptr;
};

// Reads the feature's parameters; malformed text (the portions) is listed in `problems`.
bool read_sweep_parameters(const RichParameterList& list, SweepRequest* request, QStringList* problems);

// Reads the pattern's parameters (the angle from degrees to radians).
linea_pattern_transform read_pattern_parameters(const RichParameterList& list, int* count);

// The feature class as a word ("rib", "groove", ...; "ribs", ... when plural), for messages.
QString class_word(linea_feature_class feature_class, bool plural = false);

// Every entry of a diagnostics list as "parameter: sentence [code]".
QStringList diagnostic_lines(linea_diagnostics diagnostics);

}  // namespace linea_meshlab
