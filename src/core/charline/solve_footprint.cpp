// Noting what a character-line solve on a B-spline surface read, while it runs.
#include "core/charline/solve_footprint.h"

#include <algorithm>

namespace linea::charline {
namespace {

thread_local SolveFootprint* observed = nullptr;

// The non-empty spans of `knots` whose closed interval holds t: the one
// find_span gives, and the one before it when t is its first knot.
template <typename Mark>
void spans_holding(const bspline::KnotVector& knots, double t, Mark mark) {
  const int span = knots.find_span(t);
  mark(span);
  if (knots[static_cast<std::size_t>(span)] != t) return;
  for (int s = span - 1; s >= knots.degree(); --s) {
    if (knots[static_cast<std::size_t>(s)] < knots[static_cast<std::size_t>(s + 1)]) {
      mark(s);
      return;
    }
  }
}

}  // namespace

SolveFootprint::SolveFootprint(const bspline::BSplineSurface& surface)
    : degree_u(surface.degree_u()),
      degree_v(surface.degree_v()),
      count_u(surface.count_u()),
      count_v(surface.count_v()),
      noted(static_cast<std::size_t>(count_u - degree_u) *
                static_cast<std::size_t>(count_v - degree_v),
            0) {}

std::size_t SolveFootprint::cell_index(int span_u, int span_v) const {
  return static_cast<std::size_t>(span_u - degree_u) *
             static_cast<std::size_t>(count_v - degree_v) +
         static_cast<std::size_t>(span_v - degree_v);
}

bool SolveFootprint::cell(int span_u, int span_v) const {
  return std::binary_search(cells.begin(), cells.end(),
                            static_cast<int>(cell_index(span_u, span_v)));
}

bool SolveFootprint::reads_node(int node) const {
  return std::binary_search(read_nodes.begin(), read_nodes.end(), node);
}

void SolveFootprint::note_spans(const bspline::BSplineSurface& surface, int span_u, int span_v) {
  if (surface.count_u() != count_u || surface.count_v() != count_v || span_u < degree_u ||
      span_u >= count_u || span_v < degree_v || span_v >= count_v) {
    complete = false;
    return;
  }
  noted[cell_index(span_u, span_v)] = 1;
}

void SolveFootprint::note_point(const bspline::BSplineSurface& surface, double u, double v) {
  // A parameter the evaluation itself refuses leaves the solve's error to it.
  if (surface.count_u() != count_u || surface.count_v() != count_v ||
      !(u >= surface.u_start() && u <= surface.u_end()) ||
      !(v >= surface.v_start() && v <= surface.v_end())) {
    complete = false;
    return;
  }
  spans_holding(surface.knots_u(), u, [&](int su) {
    spans_holding(surface.knots_v(), v, [&](int sv) { note_spans(surface, su, sv); });
  });
}

void SolveFootprint::note_seed(const bspline::BSplineSurface& surface, double u, double v) {
  if (surface.count_u() != count_u || surface.count_v() != count_v) complete = false;
  seeds.push_back({u, v});
}

void SolveFootprint::note_search(const bspline::BSplineSurface& surface, const bspline::Vec3& query,
                                 double best, double u, double v) {
  if (surface.count_u() != count_u || surface.count_v() != count_v) complete = false;
  searches.push_back({query, best, u, v});
}

void SolveFootprint::finish(const std::vector<bool>& fixed, const fdm::BarNetwork& network) {
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  for (std::size_t k = 0; k < noted.size(); ++k)
    if (noted[k]) cells.push_back(static_cast<int>(k));
  std::vector<char>().swap(noted);
  // A search whose seed grid was not noted (built before the solve, e.g.
  // kept from another one) would leave the grid's reads unchecked.
  if (!searches.empty() && seeds.empty()) complete = false;
  if (fixed.size() != static_cast<std::size_t>(count_u) * static_cast<std::size_t>(count_v)) {
    complete = false;
    return;
  }
  std::vector<char> read(fixed.size(), 0);
  for (std::size_t k = 0; k < fixed.size(); ++k) read[k] = fixed[k] ? 0 : 1;
  for (const fdm::Bar& bar : network.bars()) {
    const auto a = static_cast<std::size_t>(bar.first), b = static_cast<std::size_t>(bar.second);
    if (!fixed[a] || !fixed[b]) read[a] = read[b] = 1;
  }
  for (std::size_t k = 0; k < read.size(); ++k)
    if (read[k]) read_nodes.push_back(static_cast<int>(k));
}

SolveFootprint* observed_footprint() {
  return observed;
}

ObservedFootprint::ObservedFootprint(SolveFootprint* footprint) : previous_(observed) {
  observed = footprint;
}

ObservedFootprint::~ObservedFootprint() {
  observed = previous_;
}

}  // namespace linea::charline
