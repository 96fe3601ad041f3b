// BarNetwork: the Force Density Method's bars, force densities and fixed nodes over a control net.
#pragma once

#include <vector>

#include <Eigen/SparseCore>

namespace linea::fdm {

// Which bars join the nodes. The grid edges are always there; the extra
// topologies (seed Fig. 1 c, d) stiffen the net against shear and bending
// and widen the range of shapes the deformation can reach. Combine with |.
enum class Topology : unsigned {
  grid = 0,                    // (i, j)-(i+1, j) and (i, j)-(i, j+1)
  diagonals = 1u << 0,         // (i, j)-(i+1, j+1) and (i+1, j)-(i, j+1)
  second_neighbours = 1u << 1  // (i, j)-(i+2, j) and (i, j)-(i, j+2)
};

constexpr Topology operator|(Topology a, Topology b) {
  return static_cast<Topology>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool has_topology(Topology set, Topology flag) {
  return (static_cast<unsigned>(set) & static_cast<unsigned>(flag)) != 0;
}

// A bar between two nodes (flat control-point indices, first < second).
struct Bar {
  int first = 0;
  int second = 0;
};

// Nodes are the control points of a count_u x count_v net, node (i, j) at
// flat index i * count_v + j (the BSplineSurface order). Every bar carries a
// force density q = force / length > 0: positive densities keep the whole
// net in tension, which is what makes Dl positive definite and the
// equilibrium unique. Nodes are free (their position is the unknown) or
// fixed (their position is given). All nodes start free; q starts uniform.
//
// Errors: Error(Status::invalid_argument) with messages naming the
// parameter: "count_u: ...", "force_density: ...", "force_densities: ...",
// "fixed: ...", "node: ...", "rows: ...".
class BarNetwork {
 public:
  BarNetwork(int count_u, int count_v, Topology topology = Topology::grid,
             double force_density = 1.0);

  int count_u() const { return count_u_; }
  int count_v() const { return count_v_; }
  int node_count() const { return count_u_ * count_v_; }
  int index(int i, int j) const { return i * count_v_ + j; }
  Topology topology() const { return topology_; }

  // Grid bars first (along v then along u, row by row), then diagonals, then
  // second neighbours; the order of force_densities() follows it.
  const std::vector<Bar>& bars() const { return bars_; }
  int bar_count() const { return static_cast<int>(bars_.size()); }

  // The same q on every bar.
  void set_uniform_force_density(double q);
  // One q per bar, in bars() order; every q finite and > 0.
  void set_force_densities(std::vector<double> q);
  const std::vector<double>& force_densities() const { return q_; }

  void set_fixed(int node, bool fixed = true);
  // One flag per node (true = fixed).
  void set_fixed(std::vector<bool> fixed);
  // Fixes every node within `rows` rows of the net's border (rows >= 1);
  // fixing two rows keeps position and tangency along the surface boundary.
  void fix_border(int rows = 1);
  bool is_fixed(int node) const { return fixed_[static_cast<std::size_t>(node)]; }
  const std::vector<bool>& fixed() const { return fixed_; }
  // Ascending node indices of the free / the fixed nodes: this is the order
  // of the columns of Cl / Cf and of the rows of xl / xf.
  std::vector<int> free_nodes() const;
  std::vector<int> fixed_nodes() const;

  // The nb x nn branch-node matrix: row b has +1 at bars()[b].first and -1
  // at bars()[b].second, so C x is the vector of bar projections.
  Eigen::SparseMatrix<double> branch_node_matrix() const;
  // The columns of C of the free nodes (Cl, nb x nl) and of the fixed nodes
  // (Cf, nb x nf), in free_nodes() / fixed_nodes() order.
  Eigen::SparseMatrix<double> free_columns() const;
  Eigen::SparseMatrix<double> fixed_columns() const;

 private:
  Eigen::SparseMatrix<double> columns(bool fixed) const;
  void check_node(int node) const;

  int count_u_;
  int count_v_;
  Topology topology_;
  std::vector<Bar> bars_;
  std::vector<double> q_;
  std::vector<bool> fixed_;
};

}  // namespace linea::fdm
