// control_path_of_level_path() and level_path_of_control_path(): a level-k directrix through the levels an insertion reads.
#include "core/model/level_directrix.h"

#include <memory>
#include <optional>
#include <string>

#include "core/error.h"

namespace linea::model {

namespace {

// The levels an insertion at `level` reads (sweep::prepare_insertion): the
// surface's own when it holds them, else a fresh refinement of a copy.
struct ReadLevels {
  std::unique_ptr<subdiv::Surface> refined;
  const subdiv::Surface* levels = nullptr;
};

ReadLevels read_levels(const subdiv::Surface& surface, int32_t level) {
  ReadLevels out;
  if (surface.refined_level() >= level) {
    out.levels = &surface;
  } else {
    out.refined = std::make_unique<subdiv::Surface>(surface);
    out.refined->refine(level);
    out.levels = out.refined.get();
  }
  return out;
}

}  // namespace

std::vector<int32_t> control_path_of_level_path(const subdiv::Surface& surface, int32_t level,
                                                const std::vector<int32_t>& path, bool closed) {
  const ReadLevels read = read_levels(surface, level);
  std::vector<int32_t> coarser = path;
  for (int32_t at = level; at >= 1; --at) {
    std::optional<std::vector<int32_t>> parent = read.levels->parent_level_path(at, coarser, closed);
    if (!parent) {
      throw Error(Status::invalid_argument,
                  "params.directrix: the level-" + std::to_string(level) +
                      " path does not run along refined control-mesh edges (it is no refinement of a "
                      "control-mesh path, as linea_surface_level_path makes one), so the feature history "
                      "could not keep it through later edits");
    }
    coarser = std::move(*parent);
  }
  return coarser;
}

std::vector<int32_t> level_path_of_control_path(const subdiv::Surface& surface, int32_t level,
                                                const std::vector<int32_t>& path, bool closed) {
  const ReadLevels read = read_levels(surface, level);
  return read.levels->level_path(level, path, closed);
}

}  // namespace linea::model
