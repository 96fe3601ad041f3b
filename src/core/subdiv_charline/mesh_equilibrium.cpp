// MeshEquilibrium: bars from the face loops, assembly of Dl and Df, one factorisation.
#include "core/subdiv_charline/mesh_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <string>
#include <utility>

#include "core/error.h"

namespace linea::subdiv_charline {

std::vector<fdm::Bar> mesh_bars(const mesh::MeshData& data) {
  std::vector<fdm::Bar> bars;
  std::set<std::pair<int, int>> seen;
  std::size_t offset = 0;
  for (int32_t size : data.face_sizes) {
    for (int32_t k = 0; k < size; ++k) {
      const int a = data.face_vertices[offset + static_cast<std::size_t>(k)];
      const int b = data.face_vertices[offset + static_cast<std::size_t>((k + 1) % size)];
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      if (key.first != key.second && seen.insert(key).second) bars.push_back({key.first, key.second});
    }
    offset += static_cast<std::size_t>(size);
  }
  return bars;
}

MeshEquilibrium::MeshEquilibrium(int node_count, std::vector<fdm::Bar> bars, double force_density,
                                 const std::vector<bool>& fixed)
    : bars_(std::move(bars)), slot_(static_cast<std::size_t>(node_count), -1) {
  if (!(std::isfinite(force_density) && force_density > 0.0))
    throw Error(Status::invalid_argument, "force_density: must be finite and > 0");
  if (fixed.size() != slot_.size())
    throw Error(Status::invalid_argument, "fixed: " + std::to_string(fixed.size()) +
                                              " flags for " + std::to_string(node_count) + " nodes");
  std::vector<int> fixed_slot(slot_.size(), -1);
  for (int k = 0; k < node_count; ++k) {
    if (fixed[static_cast<std::size_t>(k)]) {
      fixed_slot[static_cast<std::size_t>(k)] = static_cast<int>(fixed_nodes_.size());
      fixed_nodes_.push_back(k);
    } else {
      slot_[static_cast<std::size_t>(k)] = static_cast<int>(free_nodes_.size());
      free_nodes_.push_back(k);
    }
  }

  // Free nodes with no chain of bars to a fixed node make Dl singular.
  std::vector<std::vector<int>> neighbours(slot_.size());
  for (const fdm::Bar& bar : bars_) {
    neighbours[static_cast<std::size_t>(bar.first)].push_back(bar.second);
    neighbours[static_cast<std::size_t>(bar.second)].push_back(bar.first);
  }
  std::vector<bool> anchored(fixed);
  std::deque<int> queue(fixed_nodes_.begin(), fixed_nodes_.end());
  while (!queue.empty()) {
    const int node = queue.front();
    queue.pop_front();
    for (int next : neighbours[static_cast<std::size_t>(node)]) {
      if (!anchored[static_cast<std::size_t>(next)]) {
        anchored[static_cast<std::size_t>(next)] = true;
        queue.push_back(next);
      }
    }
  }
  for (int node : free_nodes_) {
    if (!anchored[static_cast<std::size_t>(node)]) {
      throw Error(Status::invalid_argument,
                  "network: free node " + std::to_string(node) +
                      " has no path of bars to a fixed node, so its equilibrium is undetermined");
    }
  }

  // Dl = Σ_bars q (e_a − e_b)(e_a − e_b)ᵀ over the free ends; Df the free–fixed coupling.
  std::vector<Eigen::Triplet<double>> tl, tf;
  for (const fdm::Bar& bar : bars_) {
    const int ends[2] = {bar.first, bar.second};
    for (int i = 0; i < 2; ++i) {
      const int row = slot_[static_cast<std::size_t>(ends[i])];
      if (row < 0) continue;
      tl.emplace_back(row, row, force_density);
      const int other = ends[1 - i];
      const int other_free = slot_[static_cast<std::size_t>(other)];
      if (other_free >= 0) {
        tl.emplace_back(row, other_free, -force_density);
      } else {
        tf.emplace_back(row, fixed_slot[static_cast<std::size_t>(other)], -force_density);
      }
    }
  }
  dl_.resize(free_count(), free_count());
  dl_.setFromTriplets(tl.begin(), tl.end());
  df_.resize(free_count(), static_cast<Eigen::Index>(fixed_nodes_.size()));
  df_.setFromTriplets(tf.begin(), tf.end());
  if (free_nodes_.empty()) return;
  factor_.compute(dl_);
  ++factorizations_;
  if (factor_.info() != Eigen::Success)
    throw Error(Status::internal_error, "network: the factorisation of Dl failed");
}

Eigen::MatrixXd MeshEquilibrium::apply_inverse(const Eigen::MatrixXd& rhs) const {
  if (free_nodes_.empty()) return Eigen::MatrixXd(0, rhs.cols());
  return factor_.solve(rhs);
}

Eigen::MatrixXd MeshEquilibrium::free_positions(const Eigen::MatrixXd& forces,
                                                const Eigen::MatrixXd& xf) const {
  return apply_inverse(forces - df_ * xf);
}

Eigen::MatrixXd MeshEquilibrium::forces_for(const Eigen::MatrixXd& xl,
                                            const Eigen::MatrixXd& xf) const {
  return dl_ * xl + df_ * xf;
}

Eigen::MatrixXd MeshEquilibrium::gather(const std::vector<double>& positions, bool fixed) const {
  const std::vector<int>& nodes = fixed ? fixed_nodes_ : free_nodes_;
  Eigen::MatrixXd m(static_cast<Eigen::Index>(nodes.size()), 3);
  for (std::size_t a = 0; a < nodes.size(); ++a)
    for (int c = 0; c < 3; ++c)
      m(static_cast<Eigen::Index>(a), c) = positions[3 * static_cast<std::size_t>(nodes[a]) + c];
  return m;
}

std::vector<double> MeshEquilibrium::scatter_free(const std::vector<double>& positions,
                                                  const Eigen::MatrixXd& xl) const {
  std::vector<double> out = positions;
  for (std::size_t a = 0; a < free_nodes_.size(); ++a)
    for (int c = 0; c < 3; ++c)
      out[3 * static_cast<std::size_t>(free_nodes_[a]) + c] = xl(static_cast<Eigen::Index>(a), c);
  return out;
}

}  // namespace linea::subdiv_charline
