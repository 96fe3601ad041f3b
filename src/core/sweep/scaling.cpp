// The scaling function sf by arc length, evaluated at directrix vertices, and section scales.
#include "core/sweep/scaling.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace linea::sweep {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::invalid_argument, message);
}

}  // namespace

ScaleFunction::ScaleFunction(const ScalingParams& scaling,
                             const std::vector<double>& vertex_lengths, bool closed) {
  if (vertex_lengths.empty()) fail("directrix: sf needs a directrix with at least one vertex");
  total_length_ = vertex_lengths.back();
  switch (scaling.behaviour) {
    case Behaviour::constant:
      pieces_.push_back({0.0, total_length_, scaling.k, scaling.k});
      return;
    case Behaviour::monotone:
      pieces_.push_back({0.0, total_length_, scaling.k0, scaling.k1});
      return;
    case Behaviour::mixed:
      break;
  }
  // A closed d has one more length entry than vertices (back at d(0)).
  const std::size_t vertex_count = vertex_lengths.size() - (closed ? 1 : 0);
  const auto& portions = scaling.portions;
  if (portions.empty()) fail("portions: a mixed behaviour needs at least one portion");
  for (std::size_t i = 0; i < portions.size(); ++i) {
    const int32_t start = portions[i].start;
    const std::string name = "portions[" + std::to_string(i) + "].start";
    if (start < 0 || static_cast<std::size_t>(start) >= vertex_count)
      fail(name + ": position " + std::to_string(start) + " is not on the directrix");
    if (i == 0 && start != 0) fail(name + ": the first portion must start at position 0");
    if (i > 0 && start <= portions[i - 1].start)
      fail(name + ": portions must start in increasing order along the directrix");
  }
  for (std::size_t i = 0; i < portions.size(); ++i) {
    const Portion& portion = portions[i];
    const double l0 = vertex_lengths[static_cast<std::size_t>(portion.start)];
    const double l1 = i + 1 < portions.size()
                          ? vertex_lengths[static_cast<std::size_t>(portions[i + 1].start)]
                          : total_length_;
    const double v1 = portion.law == PortionLaw::monotone ? portion.k1 : portion.k0;
    pieces_.push_back({l0, l1, portion.k0, v1});
  }
}

double ScaleFunction::at_length(double l) const {
  l = std::clamp(l, 0.0, total_length_);
  // The last piece starting at or before l: at a joint the later portion wins
  // (the same value when sf is continuous there, as the checks demand).
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), l,
                             [](double value, const Piece& piece) { return value < piece.l0; });
  const Piece& piece = it == pieces_.begin() ? pieces_.front() : *(it - 1);
  const double span = piece.l1 - piece.l0;
  if (span <= 0.0) return piece.v0;
  const double u = std::clamp((l - piece.l0) / span, 0.0, 1.0);
  return piece.v0 + (piece.v1 - piece.v0) * u;
}

std::vector<double> arc_length_parameters(const curves::Polyline& directrix) {
  std::vector<double> lengths = curves::cumulative_lengths(directrix);
  if (directrix.closed && !lengths.empty()) lengths.pop_back();
  const double total = curves::length(directrix);
  for (double& l : lengths) l = total > 0.0 ? l / total : 0.0;
  return lengths;
}

std::vector<double> scale_at_vertices(const FeatureParams& params,
                                      const curves::Polyline& directrix) {
  const std::vector<double> lengths = curves::cumulative_lengths(directrix);
  const ScaleFunction sf(params.scaling, lengths, directrix.closed);
  std::vector<double> values;
  values.reserve(directrix.size());
  for (std::size_t i = 0; i < directrix.size(); ++i) values.push_back(sf.at_length(lengths[i]));
  if (vanishes_at_ends(params.feature_class) && !directrix.closed && !values.empty()) {
    values.front() = 0.0;
    values.back() = 0.0;
  }
  return values;
}

SectionScale section_scale(const ScalingParams& scaling, double sf) {
  return {scaling.alpha * (scaling.scale_width ? sf : 1.0),
          scaling.alpha * (scaling.scale_height ? sf : 1.0)};
}

std::vector<SectionScale> section_scales_at_vertices(const FeatureParams& params,
                                                     const curves::Polyline& directrix) {
  const std::vector<double> values = scale_at_vertices(params, directrix);
  std::vector<SectionScale> scales;
  scales.reserve(values.size());
  for (double sf : values) scales.push_back(section_scale(params.scaling, sf));
  if (vanishes_at_ends(params.feature_class) && !directrix.closed && !scales.empty()) {
    scales.front() = {0.0, 0.0};
    scales.back() = {0.0, 0.0};
  }
  return scales;
}

}  // namespace linea::sweep
