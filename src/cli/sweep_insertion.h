// One sweep insertion through the C API: its diagnostics and topology edit read into plain vectors.
#pragma once

#include <linea/linea.h>

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep_spec.h"

namespace linea_cli {

struct SweepDiagnostic {
  std::string code;       // the stable name, e.g. "negative_scale"
  std::string parameter;  // e.g. "k" or "directrix[3]"
  std::string message;    // a sentence for a stylist
};

struct SweepOutcome {
  bool inserted = false;
  std::vector<SweepDiagnostic> diagnostics;  // every failed check when refused, else empty
  linea_edit_summary summary{};              // meaningful when inserted
  std::vector<int32_t> removed_vertices;     // indices before the edit, ascending
  std::vector<int32_t> removed_faces;
  std::vector<int32_t> added_vertices;  // indices after the edit
  std::vector<int32_t> added_faces;
  std::vector<std::pair<int32_t, int32_t>> moved_vertices;  // (before, after)

  // Where vertex @p before of the old mesh is after the edit, or -1 if it was removed
  // (linea.h: kept vertices keep their index unless listed as moved).
  int32_t map_vertex(int32_t before) const;
};

// Inserts the feature into @p surface. A refusal by the checks is an outcome with
// inserted == false and the diagnostics (the surface is unchanged); any other failed
// call throws LineaError.
SweepOutcome insert_sweep(linea_surface surface, const SweepSpec& spec);

// [{code, parameter, message}, ...]
nlohmann::ordered_json diagnostics_to_json(const std::vector<SweepDiagnostic>& diagnostics);

// One line per diagnostic: "linea: invalid: <parameter>: <message> [<code>]".
void print_diagnostics(std::ostream& out, const std::vector<SweepDiagnostic>& diagnostics);

}  // namespace linea_cli
