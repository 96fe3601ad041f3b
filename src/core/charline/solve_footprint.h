// What a character-line solve on a B-spline surface read: the knot-span cells it evaluated, its
// seed searches, its nodes.
#pragma once

#include <array>
#include <vector>

#include "core/bspline/bspline_surface.h"
#include "core/fdm/bar_network.h"

namespace linea::charline {

// One search of a ProjectionSeeds grid: the squared distance `best` from
// `query` to its nearest seed, which sat at (u, v). Another seed that stays
// farther than that cannot change the answer.
struct SeedSearch {
  bspline::Vec3 query{};
  double best = 0.0;
  double u = 0.0;
  double v = 0.0;
};

// Filled while a solve runs under an ObservedFootprint. Everything the
// result of apply_sliding_character_line depends on is the surface's frame
// (degrees, knots, weights), the control points of the knot-span cells its
// evaluations touched (on the surface before the line and on the deformed
// ones, which differ from it at free nodes only), the free nodes and the
// fixed ends of their bars (the equilibrium), the seed grid of its
// closest-point searches (bounded by `searches`), and the bounding box of
// the net (its tolerances scale with the diagonal). A cell of span_u, span_v
// reads the control points (span_u - p .. span_u) x (span_v - q .. span_v).
// Every evaluation of a surface in the solve must be noted here, or the
// footprint would miss a read.
struct SolveFootprint {
  explicit SolveFootprint(const bspline::BSplineSurface& surface);

  // The solve's notes. A note on a net of another size (the knots the
  // fallback inserts) makes the footprint incomplete: it then holds nothing.
  void note_spans(const bspline::BSplineSurface& surface, int span_u, int span_v);
  // The cells whose closed span box holds (u, v) (both sides of a knot).
  void note_point(const bspline::BSplineSurface& surface, double u, double v);
  void note_seed(const bspline::BSplineSurface& surface, double u, double v);
  void note_search(const bspline::BSplineSurface& surface, const bspline::Vec3& query, double best,
                   double u, double v);
  // After the solve: its fixed flags (per control point) and the bars of its
  // network. The noted cells become a list (the footprint then costs the
  // size of what the solve read, not of the net); the seeds are sorted and
  // made unique.
  void finish(const std::vector<bool>& fixed, const fdm::BarNetwork& network);

  bool cell(int span_u, int span_v) const;  // after finish()
  bool reads_node(int node) const;          // after finish()

  bool complete = true;
  int degree_u = 0, degree_v = 0, count_u = 0, count_v = 0;
  std::vector<char> noted;                   // while solving: per cell, at cell_index()
  std::vector<int> cells;                    // ascending cell_index() of the noted cells
  std::vector<std::array<double, 2>> seeds;  // (u, v) of every seed of the searched grids
  std::vector<SeedSearch> searches;
  std::vector<int> read_nodes;  // ascending: the free nodes and the fixed ends of their bars

 private:
  std::size_t cell_index(int span_u, int span_v) const;  // (span_u - p) (count_v - q) + span_v - q
};

// The footprint the solves running on this thread note their reads into, or
// null. One solve runs on one thread (the C API serves a handle from one
// thread at a time), so the note needs no lock and no parameter through
// every function of the pipeline.
SolveFootprint* observed_footprint();

// Makes `footprint` the observed one for its lifetime (then restores the previous).
class ObservedFootprint {
 public:
  explicit ObservedFootprint(SolveFootprint* footprint);
  ~ObservedFootprint();
  ObservedFootprint(const ObservedFootprint&) = delete;
  ObservedFootprint& operator=(const ObservedFootprint&) = delete;

 private:
  SolveFootprint* previous_;
};

}  // namespace linea::charline
