// Internal pieces of check_feature: one checker per parameter group, and message helpers.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh/control_mesh.h"
#include "core/sweep/checks.h"

namespace linea::sweep::detail {

// What the scaling checks need to know about the directrix once it is checked.
struct DirectrixShape {
  std::size_t vertex_count = 0;  // after normalisation (closing vertex once)
  bool closed = false;
  bool usable = false;  // long enough that portion positions can be judged
};

using Diagnostics = std::vector<Diagnostic>;

void check_section(const FeatureParams& params, const CheckTolerances& tolerances,
                   Diagnostics& out);
DirectrixShape check_directrix(const FeatureParams& params, const mesh::ControlMesh& mesh,
                               const CheckTolerances& tolerances, Diagnostics& out);
void check_scaling(const FeatureParams& params, const DirectrixShape& directrix,
                   const CheckTolerances& tolerances, Diagnostics& out);

// A number as a stylist reads it: up to 6 significant digits, '.' as the
// decimal point whatever the host's locale.
std::string number_text(double value);
// "name[index]" / "name[index].field".
std::string indexed(const std::string& name, std::size_t index, const char* field = nullptr);
// The class name with its article: "a rib".
std::string a_class(FeatureClass c);

}  // namespace linea::sweep::detail
