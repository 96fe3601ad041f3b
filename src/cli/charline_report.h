// The report of a `linea charline` run: the C report with room for every line, and its JSON keys.
#pragma once

#include <linea/linea.h>

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace linea_cli {

// A linea_charline_report whose per-line array holds every line of `params`
// (the targets, then the limiting lines). Not copyable: the report points
// into its own array.
class CharlineReport {
 public:
  explicit CharlineReport(const linea_charline_params& params);
  CharlineReport(const CharlineReport&) = delete;
  CharlineReport& operator=(const CharlineReport&) = delete;

  linea_charline_report* get() { return &report_; }
  const linea_charline_report& operator*() const { return report_; }
  const linea_charline_report* operator->() const { return &report_; }

  // The keys both variants report: lines, iterations, knots_added,
  // free_nodes, gaussian_curvature_range, solve_ms.
  void write_json(nlohmann::ordered_json& json) const;

 private:
  std::size_t target_count_;
  std::vector<linea_charline_line_report> lines_;
  linea_charline_report report_{};
};

}  // namespace linea_cli
