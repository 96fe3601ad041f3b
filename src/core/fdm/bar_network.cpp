// BarNetwork: bars of the chosen topologies, validated force densities and node mobility.
#include "core/fdm/bar_network.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/fdm/messages.h"

namespace linea::fdm {

namespace {

[[noreturn]] void throw_invalid(const std::string& name, const std::string& what) {
  throw Error(Status::invalid_argument, name + ": " + what);
}

void check_count(const std::string& name, int count) {
  if (count < 1) throw_invalid(name, std::to_string(count) + " is not a positive node count");
}

void check_density(const std::string& name, double q) {
  if (!std::isfinite(q) || !(q > 0.0)) {
    throw_invalid(name, detail::number(q) +
                            " is not a valid force density; it must be finite and > 0 so that "
                            "every bar stays in tension");
  }
}

constexpr unsigned known_topologies =
    static_cast<unsigned>(Topology::diagonals) | static_cast<unsigned>(Topology::second_neighbours);

}  // namespace

BarNetwork::BarNetwork(int count_u, int count_v, Topology topology, double force_density)
    : count_u_(count_u), count_v_(count_v), topology_(topology) {
  check_count("count_u", count_u);
  check_count("count_v", count_v);
  if (static_cast<long long>(count_u) * count_v > std::numeric_limits<int>::max() / 4) {
    throw_invalid("count_u", "a " + std::to_string(count_u) + " x " + std::to_string(count_v) +
                                 " net is too large");
  }
  if ((static_cast<unsigned>(topology) & ~known_topologies) != 0) {
    throw_invalid("topology",
                  std::to_string(static_cast<unsigned>(topology)) + " has unknown flags");
  }
  check_density("force_density", force_density);

  auto add = [this](int i0, int j0, int i1, int j1) {
    const int a = index(i0, j0);
    const int b = index(i1, j1);
    bars_.push_back(a < b ? Bar{a, b} : Bar{b, a});
  };
  for (int i = 0; i < count_u; ++i) {
    for (int j = 0; j < count_v; ++j) {
      if (j + 1 < count_v) add(i, j, i, j + 1);
      if (i + 1 < count_u) add(i, j, i + 1, j);
    }
  }
  if (has_topology(topology, Topology::diagonals)) {
    for (int i = 0; i + 1 < count_u; ++i) {
      for (int j = 0; j + 1 < count_v; ++j) {
        add(i, j, i + 1, j + 1);
        add(i + 1, j, i, j + 1);
      }
    }
  }
  if (has_topology(topology, Topology::second_neighbours)) {
    for (int i = 0; i < count_u; ++i) {
      for (int j = 0; j < count_v; ++j) {
        if (j + 2 < count_v) add(i, j, i, j + 2);
        if (i + 2 < count_u) add(i, j, i + 2, j);
      }
    }
  }
  q_.assign(bars_.size(), force_density);
  fixed_.assign(static_cast<std::size_t>(node_count()), false);
}

void BarNetwork::set_uniform_force_density(double q) {
  check_density("force_density", q);
  q_.assign(bars_.size(), q);
}

void BarNetwork::set_force_densities(std::vector<double> q) {
  if (q.size() != bars_.size()) {
    throw_invalid("force_densities", std::to_string(q.size()) + " values given for " +
                                         std::to_string(bars_.size()) + " bars");
  }
  for (std::size_t b = 0; b < q.size(); ++b) {
    if (!std::isfinite(q[b]) || !(q[b] > 0.0)) {
      const Bar& bar = bars_[b];
      throw_invalid("force_densities",
                    "bar " + std::to_string(b) + " (" + detail::node_name(bar.first, count_v_) +
                        " to " + detail::node_name(bar.second, count_v_) +
                        ") has q = " + detail::number(q[b]) +
                        "; force densities must be finite and > 0 so that every bar stays in "
                        "tension");
    }
  }
  q_ = std::move(q);
}

void BarNetwork::check_node(int node) const {
  if (node < 0 || node >= node_count()) {
    throw_invalid("node", std::to_string(node) + " is not a node of the " +
                              std::to_string(count_u_) + " x " + std::to_string(count_v_) +
                              " net (0.." + std::to_string(node_count() - 1) + ")");
  }
}

void BarNetwork::set_fixed(int node, bool fixed) {
  check_node(node);
  fixed_[static_cast<std::size_t>(node)] = fixed;
}

void BarNetwork::set_fixed(std::vector<bool> fixed) {
  if (fixed.size() != fixed_.size()) {
    throw_invalid("fixed", std::to_string(fixed.size()) + " flags given for " +
                               std::to_string(fixed_.size()) + " nodes");
  }
  fixed_ = std::move(fixed);
}

void BarNetwork::fix_border(int rows) {
  if (rows < 1) throw_invalid("rows", std::to_string(rows) + " is not a positive row count");
  for (int i = 0; i < count_u_; ++i) {
    for (int j = 0; j < count_v_; ++j) {
      if (i < rows || j < rows || i >= count_u_ - rows || j >= count_v_ - rows) {
        fixed_[static_cast<std::size_t>(index(i, j))] = true;
      }
    }
  }
}

std::vector<int> BarNetwork::free_nodes() const {
  std::vector<int> nodes;
  for (int k = 0; k < node_count(); ++k) {
    if (!is_fixed(k)) nodes.push_back(k);
  }
  return nodes;
}

std::vector<int> BarNetwork::fixed_nodes() const {
  std::vector<int> nodes;
  for (int k = 0; k < node_count(); ++k) {
    if (is_fixed(k)) nodes.push_back(k);
  }
  return nodes;
}

Eigen::SparseMatrix<double> BarNetwork::branch_node_matrix() const {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(2 * bars_.size());
  for (std::size_t b = 0; b < bars_.size(); ++b) {
    entries.emplace_back(static_cast<int>(b), bars_[b].first, 1.0);
    entries.emplace_back(static_cast<int>(b), bars_[b].second, -1.0);
  }
  Eigen::SparseMatrix<double> c(bar_count(), node_count());
  c.setFromTriplets(entries.begin(), entries.end());
  return c;
}

Eigen::SparseMatrix<double> BarNetwork::columns(bool fixed) const {
  // Column of each node within the kept group, -1 for the other group.
  std::vector<int> column(fixed_.size(), -1);
  int count = 0;
  for (std::size_t k = 0; k < fixed_.size(); ++k) {
    if (fixed_[k] == fixed) column[k] = count++;
  }
  // Written in compressed form directly: the entries of each column are
  // counted, then filled in bar order, which is the row order a compressed
  // column keeps (a bar joins two different nodes, so no row repeats).
  std::vector<int> outer(static_cast<std::size_t>(count) + 1, 0);
  for (const Bar& bar : bars_) {
    for (const int node : {bar.first, bar.second}) {
      const int c = column[static_cast<std::size_t>(node)];
      if (c >= 0) ++outer[static_cast<std::size_t>(c) + 1];
    }
  }
  for (std::size_t c = 0; c < static_cast<std::size_t>(count); ++c) outer[c + 1] += outer[c];
  std::vector<int> rows(static_cast<std::size_t>(outer.back()));
  std::vector<double> values(rows.size());
  std::vector<int> next(outer.begin(), outer.end() - 1);
  for (std::size_t b = 0; b < bars_.size(); ++b) {
    const int ends[2] = {bars_[b].first, bars_[b].second};
    for (int e = 0; e < 2; ++e) {
      const int c = column[static_cast<std::size_t>(ends[e])];
      if (c < 0) continue;
      const auto at = static_cast<std::size_t>(next[static_cast<std::size_t>(c)]++);
      rows[at] = static_cast<int>(b);
      values[at] = e == 0 ? 1.0 : -1.0;
    }
  }
  return Eigen::Map<const Eigen::SparseMatrix<double>>(bar_count(), count,
                                                       static_cast<Eigen::Index>(rows.size()),
                                                       outer.data(), rows.data(), values.data());
}

Eigen::SparseMatrix<double> BarNetwork::free_columns() const {
  return columns(false);
}
Eigen::SparseMatrix<double> BarNetwork::fixed_columns() const {
  return columns(true);
}

}  // namespace linea::fdm
