// The scaling checks: alpha, factor signs, monotone and mixed consistency (SPEC 2.2, 2.3).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/sweep/checks_detail.h"

namespace linea::sweep::detail {
namespace {

class ScalingChecker {
 public:
  ScalingChecker(const FeatureParams& params, const DirectrixShape& directrix,
                 const CheckTolerances& tolerances, Diagnostics& out)
      : params_(params),
        scaling_(params.scaling),
        directrix_(directrix),
        tolerances_(tolerances),
        out_(out) {}

  void run() {
    const std::size_t before = out_.size();
    check_alpha();
    switch (scaling_.behaviour) {
      case Behaviour::constant:
        if (check_factor(scaling_.k, "k")) factors_ = {scaling_.k};
        break;
      case Behaviour::monotone:
        check_monotone();
        break;
      case Behaviour::mixed:
        check_mixed();
        break;
    }
    // These two judge the whole law: only worth saying when the law itself is sound.
    if (out_.size() == before) check_zero_everywhere();
    check_effect();
  }

 private:
  bool same(double a, double b) const {
    const double magnitude = std::max({1.0, std::abs(a), std::abs(b)});
    return std::abs(a - b) <= tolerances_.scale * magnitude;
  }

  void add(DiagnosticCode code, std::string parameter, std::string message) {
    out_.push_back({code, std::move(parameter), std::move(message)});
  }

  void check_alpha() {
    const double alpha = scaling_.alpha;
    if (!std::isfinite(alpha)) {
      add(DiagnosticCode::non_finite_value, "alpha",
          "the pre-scale alpha is not a finite number; use 1 to keep the section's size");
    } else if (alpha <= 0.0) {
      add(DiagnosticCode::alpha_not_positive, "alpha",
          "the pre-scale alpha is " + number_text(alpha) +
              "; it must be more than 0 (1 keeps the section's size)");
    }
  }

  // A finite factor >= 0; says what is wrong otherwise.
  bool check_factor(double value, const std::string& name) {
    if (!std::isfinite(value)) {
      add(DiagnosticCode::non_finite_value, name,
          "the scale factor " + name + " is not a finite number");
      return false;
    }
    if (value < 0.0) {
      add(DiagnosticCode::negative_scale, name,
          "the scale factor " + name + " is " + number_text(value) +
              "; scale factors must be 0 or more");
      return false;
    }
    return true;
  }

  void check_monotone() {
    const bool k0_ok = check_factor(scaling_.k0, "k0");
    const bool k1_ok = check_factor(scaling_.k1, "k1");
    if (k0_ok && k1_ok) {
      factors_ = {scaling_.k0, scaling_.k1};
      if (same(scaling_.k0, scaling_.k1)) {
        add(DiagnosticCode::monotone_equal_factors, "k0, k1",
            "a monotone scale must change along the directrix, but k0 and k1 are both " +
                number_text(scaling_.k0) + "; use a constant behaviour instead");
      }
    }
    if (directrix_.closed) {
      add(DiagnosticCode::monotone_closed_directrix, "directrix",
          "a monotone scale grows from one end of the directrix to the other, so the "
          "directrix must be open, but it is closed");
    }
  }

  static double end_value(const Portion& portion) {
    return portion.law == PortionLaw::monotone ? portion.k1 : portion.k0;
  }

  void check_mixed() {
    const std::vector<Portion>& portions = scaling_.portions;
    if (portions.empty()) {
      add(DiagnosticCode::portions_missing, "portions",
          "a mixed behaviour needs at least one portion, the first starting at the "
          "directrix's first vertex (position 0)");
      return;
    }
    bool factors_ok = true;
    for (std::size_t i = 0; i < portions.size(); ++i) {
      factors_ok &= check_factor(portions[i].k0, indexed("portions", i, "k0"));
      if (portions[i].law == PortionLaw::monotone)
        factors_ok &= check_factor(portions[i].k1, indexed("portions", i, "k1"));
    }
    const bool layout_ok = check_portion_layout();
    if (!factors_ok) return;
    for (const Portion& portion : portions) {
      factors_.push_back(portion.k0);
      factors_.push_back(end_value(portion));
    }
    if (layout_ok) check_mixed_values();
  }

  // Portion starts: on d, the first at 0, strictly increasing. True when sf
  // can be evaluated (an empty last portion is reported but harmless).
  bool check_portion_layout() {
    if (!directrix_.usable) return false;  // the directrix's own diagnostics say why
    const std::vector<Portion>& portions = scaling_.portions;
    const std::size_t n = directrix_.vertex_count;
    bool ok = true;
    bool have_previous = false;
    int32_t previous = 0;
    for (std::size_t i = 0; i < portions.size(); ++i) {
      const int32_t start = portions[i].start;
      const std::string name = indexed("portions", i, "start");
      if (start < 0 || static_cast<std::size_t>(start) >= n) {
        add(DiagnosticCode::portion_start_not_on_directrix, name,
            "portion " + std::to_string(i) + " starts at position " + std::to_string(start) +
                ", but the directrix has positions 0 to " + std::to_string(n - 1));
        ok = false;
        continue;
      }
      if (i == 0 && start != 0) {
        add(DiagnosticCode::portions_do_not_cover, name,
            "the first portion starts at position " + std::to_string(start) +
                ", so the directrix before it belongs to no portion; start it at 0");
        ok = false;
      }
      if (have_previous && start <= previous) {
        add(DiagnosticCode::portions_unordered, name,
            "portion " + std::to_string(i) + " starts at position " + std::to_string(start) +
                ", which is not after the previous portion's start (position " +
                std::to_string(previous) +
                "); portions must follow each other along the "
                "directrix");
        ok = false;
      }
      if (!directrix_.closed && static_cast<std::size_t>(start) == n - 1) {
        add(DiagnosticCode::portion_empty, name,
            "portion " + std::to_string(i) +
                " starts at the last vertex of the directrix "
                "(position " +
                std::to_string(start) + "), so it covers nothing");
      }
      have_previous = true;
      previous = std::max(previous, start);
    }
    return ok;
  }

  void check_mixed_values() {
    const std::vector<Portion>& portions = scaling_.portions;
    for (std::size_t i = 1; i < portions.size(); ++i) {
      const double before = end_value(portions[i - 1]), after = portions[i].k0;
      if (!same(before, after)) {
        add(DiagnosticCode::mixed_discontinuous, indexed("portions", i, "k0"),
            "portion " + std::to_string(i) + " starts at scale " + number_text(after) +
                ", but portion " + std::to_string(i - 1) + " ends there (position " +
                std::to_string(portions[i].start) + ") at " + number_text(before) +
                ": the scale would jump");
      }
    }
    const double first = portions.front().k0, last = end_value(portions.back());
    if (directrix_.closed) {
      if (!same(first, last)) {
        add(DiagnosticCode::mixed_closed_mismatch, "portions",
            "the directrix is closed, so the scale must end where it starts: it starts at " +
                number_text(first) + " and the last portion ends at " + number_text(last));
      }
      return;
    }
    const double maximum = *std::max_element(factors_.begin(), factors_.end());
    const bool at_start = same(first, maximum), at_end = same(last, maximum);
    if (at_start || at_end) {
      const std::string where = at_start && at_end ? "at both ends"
                                : at_start         ? "at the start"
                                                   : "at the end";
      add(DiagnosticCode::mixed_maximum_at_end, "portions",
          "on an open directrix a mixed scale must reach its maximum strictly inside, but its "
          "maximum " +
              number_text(maximum) + " is reached " + where +
              " of the directrix; use a monotone or constant behaviour for that");
    }
  }

  // The factors of the behaviour in use, as a diagnostic's parameter.
  const char* factor_parameters() const {
    switch (scaling_.behaviour) {
      case Behaviour::constant:
        return "k";
      case Behaviour::monotone:
        return "k0, k1";
      case Behaviour::mixed:
        break;
    }
    return "portions";
  }

  void check_zero_everywhere() {
    if (factors_.empty()) return;
    const bool all_zero =
        std::all_of(factors_.begin(), factors_.end(), [&](double k) { return same(k, 0.0); });
    if (all_zero) {
      add(DiagnosticCode::scale_zero_everywhere, factor_parameters(),
          "the scale is 0 along the whole directrix, so " + a_class(params_.feature_class) +
              " would be flat: there would be nothing to build");
    }
  }

  void check_effect() {
    if (scaling_.scale_width || scaling_.scale_height) return;
    if (scaling_.behaviour == Behaviour::constant && same(scaling_.k, 1.0)) return;
    add(DiagnosticCode::scale_has_no_effect, "scale_width, scale_height",
        "neither the width nor the height is scaled, so the " +
            std::string(behaviour_name(scaling_.behaviour)) +
            " scale has no effect: scale at least one of them, or use alpha to resize the "
            "whole section");
  }

  const FeatureParams& params_;
  const ScalingParams& scaling_;
  const DirectrixShape& directrix_;
  const CheckTolerances& tolerances_;
  Diagnostics& out_;
  std::vector<double> factors_;  // every value sf takes at a joint or end, once they are sound
};

}  // namespace

void check_scaling(const FeatureParams& params, const DirectrixShape& directrix,
                   const CheckTolerances& tolerances, Diagnostics& out) {
  ScalingChecker(params, directrix, tolerances, out).run();
}

}  // namespace linea::sweep::detail
