// Equilibrium: assembly of Dl and Df, the connectivity check, one factorisation and the solves.
#include "core/fdm/equilibrium.h"

#include <deque>
#include <string>

#include "core/error.h"
#include "core/fdm/ldlt_solve.h"
#include "core/fdm/messages.h"

namespace linea::fdm {

namespace {

// Free nodes that no chain of bars links to a fixed node. Their rows of Dl
// form a pure Laplacian block (constant vectors in its kernel), so Dl is
// singular; finding them on the graph names them, which a failed pivot
// would not (and round-off may even hide the failure from the factor).
std::vector<int> floating_nodes(const BarNetwork& network) {
  const auto n = static_cast<std::size_t>(network.node_count());
  // The neighbours of node k are neighbours[start[k] .. start[k + 1]), in
  // bar order (one array instead of a growing list per node).
  std::vector<int> start(n + 1, 0);
  for (const Bar& bar : network.bars()) {
    ++start[static_cast<std::size_t>(bar.first) + 1];
    ++start[static_cast<std::size_t>(bar.second) + 1];
  }
  for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
  std::vector<int> neighbours(static_cast<std::size_t>(start[n]));
  std::vector<int> filled(start.begin(), start.end() - 1);
  for (const Bar& bar : network.bars()) {
    neighbours[static_cast<std::size_t>(filled[static_cast<std::size_t>(bar.first)]++)] =
        bar.second;
    neighbours[static_cast<std::size_t>(filled[static_cast<std::size_t>(bar.second)]++)] =
        bar.first;
  }
  std::vector<bool> anchored(n, false);
  std::deque<int> queue;
  for (int node : network.fixed_nodes()) {
    anchored[static_cast<std::size_t>(node)] = true;
    queue.push_back(node);
  }
  while (!queue.empty()) {
    const int node = queue.front();
    queue.pop_front();
    const auto k = static_cast<std::size_t>(node);
    for (int e = start[k]; e < start[k + 1]; ++e) {
      const int next = neighbours[static_cast<std::size_t>(e)];
      if (!anchored[static_cast<std::size_t>(next)]) {
        anchored[static_cast<std::size_t>(next)] = true;
        queue.push_back(next);
      }
    }
  }
  std::vector<int> floating;
  for (std::size_t k = 0; k < n; ++k) {
    if (!anchored[k]) floating.push_back(static_cast<int>(k));
  }
  return floating;
}

void check_rows(const char* name, const Eigen::MatrixXd& m, int rows, int cols) {
  if (m.rows() != rows || m.cols() != cols) {
    throw Error(Status::invalid_argument, std::string(name) + ": a " + std::to_string(m.rows()) +
                                              " x " + std::to_string(m.cols()) +
                                              " matrix was given, " + std::to_string(rows) + " x " +
                                              std::to_string(cols) + " is needed");
  }
}

}  // namespace

Equilibrium::Equilibrium(const BarNetwork& network)
    : network_(network),
      free_nodes_(network.free_nodes()),
      fixed_nodes_(network.fixed_nodes()),
      slot_(static_cast<std::size_t>(network.node_count()), -1) {
  for (std::size_t a = 0; a < free_nodes_.size(); ++a) {
    slot_[static_cast<std::size_t>(free_nodes_[a])] = static_cast<int>(a);
  }
  const std::vector<int> floating = floating_nodes(network_);
  if (!floating.empty()) {
    throw Error(Status::invalid_argument,
                "network: " + std::to_string(floating.size()) + " free node" +
                    (floating.size() == 1 ? "" : "s") + " (" +
                    detail::node_list(floating, network_.count_v()) +
                    (floating.size() == 1 ? ") has" : ") have") +
                    " no path of bars to a fixed node, so their equilibrium is "
                    "undetermined (Dl is singular); fix at least one node in each such group");
  }

  const Eigen::SparseMatrix<double> cl = network_.free_columns();
  const Eigen::SparseMatrix<double> cf = network_.fixed_columns();
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(
      network_.force_densities().data(),
      static_cast<Eigen::Index>(network_.force_densities().size()));
  const Eigen::SparseMatrix<double> qcl = q.asDiagonal() * cl;
  dl_ = Eigen::SparseMatrix<double>(cl.transpose() * qcl);
  df_ = Eigen::SparseMatrix<double>(qcl.transpose() * cf);  // (Q Cl)ᵀ Cf = Clᵀ Q Cf
  dl_.makeCompressed();
  df_.makeCompressed();

  if (free_nodes_.empty()) return;  // nothing to factor: every node is given
  factor_.compute(dl_);
  ++factorizations_;
  if (factor_.info() != Eigen::Success) {
    throw Error(Status::internal_error,
                "network: the factorisation of Dl (" + std::to_string(free_count()) +
                    " free nodes) failed although every free node is linked to a fixed one");
  }
}

Eigen::MatrixXd Equilibrium::apply_inverse(const Eigen::MatrixXd& rhs) const {
  if (rhs.rows() != free_count()) {
    throw Error(Status::invalid_argument, "rhs: " + std::to_string(rhs.rows()) +
                                              " rows given, Dl has " +
                                              std::to_string(free_count()));
  }
  if (free_nodes_.empty()) return Eigen::MatrixXd(0, rhs.cols());
  // Several columns per sweep of the factor; the same values as factor_.solve(rhs).
  return solve_in_sweeps(factor_, rhs);
}

void Equilibrium::apply_inverse(const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                                Eigen::Ref<Eigen::MatrixXd> out,
                                std::vector<double>& scratch) const {
  if (rhs.rows() != free_count() || out.rows() != rhs.rows() || out.cols() != rhs.cols()) {
    throw Error(Status::invalid_argument, "rhs: " + std::to_string(rhs.rows()) + " x " +
                                              std::to_string(rhs.cols()) + " given into " +
                                              std::to_string(out.rows()) + " x " +
                                              std::to_string(out.cols()) + ", Dl has " +
                                              std::to_string(free_count()) + " rows");
  }
  if (free_nodes_.empty()) return;
  solve_in_sweeps(factor_, rhs, out, scratch);
}

Eigen::MatrixXd Equilibrium::free_positions(const Eigen::MatrixXd& forces,
                                            const Eigen::MatrixXd& fixed_positions) const {
  check_rows("forces", forces, free_count(), 3);
  check_rows("fixed_positions", fixed_positions, fixed_count(), 3);
  const Eigen::MatrixXd rhs = forces - df_ * fixed_positions;
  return apply_inverse(rhs);
}

Eigen::MatrixXd Equilibrium::forces_for(const Eigen::MatrixXd& free_positions,
                                        const Eigen::MatrixXd& fixed_positions) const {
  check_rows("free_positions", free_positions, free_count(), 3);
  check_rows("fixed_positions", fixed_positions, fixed_count(), 3);
  return dl_ * free_positions + df_ * fixed_positions;
}

void Equilibrium::check_points(const std::vector<Vec3>& points) const {
  if (points.size() != static_cast<std::size_t>(node_count())) {
    throw Error(Status::invalid_argument, "points: " + std::to_string(points.size()) +
                                              " points given for a net of " +
                                              std::to_string(node_count()) + " nodes");
  }
}

namespace {

Eigen::MatrixXd gather(const std::vector<Vec3>& points, const std::vector<int>& nodes) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(nodes.size()), 3);
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const Vec3& p = points[static_cast<std::size_t>(nodes[a])];
    for (int c = 0; c < 3; ++c) m(static_cast<Eigen::Index>(a), c) = p[static_cast<std::size_t>(c)];
  }
  return m;
}

}  // namespace

Eigen::MatrixXd Equilibrium::gather_free(const std::vector<Vec3>& points) const {
  check_points(points);
  return gather(points, free_nodes_);
}

Eigen::MatrixXd Equilibrium::gather_fixed(const std::vector<Vec3>& points) const {
  check_points(points);
  return gather(points, fixed_nodes_);
}

std::vector<Vec3> Equilibrium::scatter_free(const std::vector<Vec3>& points,
                                            const Eigen::MatrixXd& free_positions) const {
  check_points(points);
  check_rows("free_positions", free_positions, free_count(), 3);
  std::vector<Vec3> out = points;
  for (std::size_t a = 0; a < free_nodes_.size(); ++a) {
    Vec3& p = out[static_cast<std::size_t>(free_nodes_[a])];
    for (int c = 0; c < 3; ++c)
      p[static_cast<std::size_t>(c)] = free_positions(static_cast<Eigen::Index>(a), c);
  }
  return out;
}

}  // namespace linea::fdm
