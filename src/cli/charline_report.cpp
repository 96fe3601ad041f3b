// The report of a `linea charline` run, shared by the B-spline and the subdivision-surface variants.
#include "charline_report.h"

#include <cstring>

namespace linea_cli {

CharlineReport::CharlineReport(const linea_charline_params& params)
    : target_count_(params.extra_target_count + 1),
      lines_(target_count_ + 1 + params.extra_limiting_count) {
  std::memset(&report_, 0, sizeof(report_));
  report_.struct_size = sizeof(report_);
  report_.lines = lines_.data();
  report_.line_capacity = lines_.size();
}

void CharlineReport::write_json(nlohmann::ordered_json& json) const {
  json["lines"] = nlohmann::ordered_json::array();
  for (int32_t k = 0; k < report_.line_count; ++k) {
    const linea_charline_line_report& line = lines_[static_cast<std::size_t>(k)];
    json["lines"].push_back(
        {{"kind", static_cast<std::size_t>(k) < target_count_ ? "target" : "limiting"},
         {"max_relative_deviation", line.relative_deviation},
         {"constraints", line.position_constraints + line.tangency_constraints}});
  }
  json["iterations"] = report_.iterations;
  json["knots_added"] = report_.knots_added;
  json["free_nodes"] = report_.free_nodes;
  json["gaussian_curvature_range"] = {report_.gaussian_min, report_.gaussian_max};
  json["solve_ms"] = report_.solve_ms;
}

}  // namespace linea_cli
