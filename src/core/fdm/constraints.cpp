// ConstraintSet: validation, naming and the linearisation of G through the basis weights.
#include "core/fdm/constraints.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/fdm/messages.h"

namespace linea::fdm {

int row_count(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::position:
      return 3;
    case ConstraintKind::tangency:
      return 2;
    case ConstraintKind::on_plane:
    case ConstraintKind::plane_distance:
      return 1;
  }
  return 0;
}

const char* kind_name(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::position:
      return "position";
    case ConstraintKind::on_plane:
      return "on plane";
    case ConstraintKind::plane_distance:
      return "plane distance";
    case ConstraintKind::tangency:
      return "tangency";
  }
  return "unknown";
}

namespace {

bool finite(const Vec3& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

}  // namespace

int ConstraintSet::rows_of(int k) const {
  return fdm::row_count((*this)[k].kind);
}

std::string ConstraintSet::describe(int k) const {
  const Constraint& c = (*this)[k];
  std::string text = "constraint " + std::to_string(k);
  if (!c.name.empty()) text += " '" + c.name + "'";
  return text + " (" + kind_name(c.kind) + " at (u, v) = (" + detail::number(c.u) + ", " +
         detail::number(c.v) + "))";
}

std::string ConstraintSet::describe_row(int row) const {
  const int k = constraint_of_row(row);
  const int local = row - first_row(k);
  switch ((*this)[k].kind) {
    case ConstraintKind::position:
      return describe(k) + ", row " + "xyz"[local];
    case ConstraintKind::tangency:
      return describe(k) + (local == 0 ? ", row Pu·N" : ", row Pv·N");
    default:
      return describe(k);
  }
}

int ConstraintSet::add(Constraint c) {
  const int k = size();
  auto fail = [&](const std::string& what) {
    std::string text = "constraint " + std::to_string(k);
    if (!c.name.empty()) text += " '" + c.name + "'";
    throw Error(Status::invalid_argument, text + " (" + kind_name(c.kind) + "): " + what);
  };
  if (!std::isfinite(c.u) || !std::isfinite(c.v)) {
    fail("(u, v) = (" + detail::number(c.u) + ", " + detail::number(c.v) + ") is not finite");
  }
  if (c.kind == ConstraintKind::position && !finite(c.target)) {
    fail("target " + detail::triple(c.target[0], c.target[1], c.target[2]) + " is not finite");
  }
  if (c.kind != ConstraintKind::position) {
    if (!finite(c.plane.point) || !finite(c.plane.normal)) {
      fail("the plane has a non-finite point or normal");
    }
    const double length = std::sqrt(subdiv::dot(c.plane.normal, c.plane.normal));
    if (!(length > 0.0)) fail("the plane normal is the zero vector");
    for (double& x : c.plane.normal) x /= length;
  }
  if (c.kind == ConstraintKind::plane_distance && !std::isfinite(c.distance)) {
    fail("distance " + detail::number(c.distance) + " is not finite");
  }
  first_row_.push_back(row_count());
  row_owner_.insert(row_owner_.end(), static_cast<std::size_t>(fdm::row_count(c.kind)), k);
  constraints_.push_back(std::move(c));
  return k;
}

// Each add_* fills the fields its kind uses; add() checks them.
int ConstraintSet::add_position(double u, double v, const Vec3& target, std::string name) {
  return add({ConstraintKind::position, u, v, target, {}, 0.0, std::move(name)});
}

int ConstraintSet::add_on_plane(double u, double v, const Plane& plane, std::string name) {
  return add({ConstraintKind::on_plane, u, v, {}, plane, 0.0, std::move(name)});
}

int ConstraintSet::add_plane_distance(double u, double v, const Plane& plane, double distance,
                                      std::string name) {
  return add({ConstraintKind::plane_distance, u, v, {}, plane, distance, std::move(name)});
}

int ConstraintSet::add_tangency(double u, double v, const Plane& plane, std::string name) {
  return add({ConstraintKind::tangency, u, v, {}, plane, 0.0, std::move(name)});
}

Linearisation ConstraintSet::linearise_factored(const bspline::BSplineSurface& surface) const {
  const std::vector<Vec3>& x = surface.control_points();
  Linearisation out;
  out.residuals = Eigen::VectorXd::Zero(row_count());
  out.directions = Eigen::MatrixX3d::Zero(row_count(), 3);
  out.weight_of_row.assign(static_cast<std::size_t>(row_count()), 0);
  // W is built column by column in compressed form: a point's basis
  // weights come in ascending node order (r-major over its (p+1) x (q+1)
  // control points), which is the order a compressed column keeps.
  std::vector<int> outer{0};
  std::vector<int> inner;
  std::vector<double> values;
  int columns = 0;

  for (int k = 0; k < size(); ++k) {
    const Constraint& c = (*this)[k];
    bspline::BasisWeights w;
    try {
      w = surface.basis_weights(c.u, c.v);
    } catch (const Error& e) {
      throw Error(e.status(), describe(k) + ": " + e.what());
    }
    // A new column of W holding `coeff`, and the value Σ coeff_k x_k.
    auto weight_column = [&](const std::vector<double>& coeff, Vec3& value) {
      value = {0.0, 0.0, 0.0};
      const std::size_t start = inner.size();
      for (std::size_t m = 0; m < w.indices.size(); ++m) {
        inner.push_back(w.indices[m]);
        values.push_back(coeff[m]);
        const Vec3& p = x[static_cast<std::size_t>(w.indices[m])];
        for (std::size_t d = 0; d < 3; ++d) value[d] += coeff[m] * p[d];
      }
      if (!std::is_sorted(inner.begin() + static_cast<std::ptrdiff_t>(start), inner.end())) {
        // Not the order basis_weights gives; sort the column's entries by node.
        std::vector<std::pair<int, double>> column;
        for (std::size_t e = start; e < inner.size(); ++e) column.emplace_back(inner[e], values[e]);
        std::sort(column.begin(), column.end());
        for (std::size_t e = 0; e < column.size(); ++e) {
          inner[start + e] = column[e].first;
          values[start + e] = column[e].second;
        }
      }
      outer.push_back(static_cast<int>(inner.size()));
      return columns++;
    };
    auto set_row = [&](int row, int column, const Vec3& direction, double residual) {
      out.weight_of_row[static_cast<std::size_t>(row)] = column;
      out.directions.row(row) << direction[0], direction[1], direction[2];
      out.residuals(row) = residual;
    };
    const int row = first_row(k);
    const Vec3& n = c.plane.normal;
    Vec3 value;
    switch (c.kind) {
      case ConstraintKind::position: {
        const int column = weight_column(w.alpha, value);
        set_row(row, column, {1.0, 0.0, 0.0}, value[0] - c.target[0]);
        set_row(row + 1, column, {0.0, 1.0, 0.0}, value[1] - c.target[1]);
        set_row(row + 2, column, {0.0, 0.0, 1.0}, value[2] - c.target[2]);
        break;
      }
      case ConstraintKind::on_plane:
      case ConstraintKind::plane_distance: {
        const int column = weight_column(w.alpha, value);
        const Vec3 mp{value[0] - c.plane.point[0], value[1] - c.plane.point[1],
                      value[2] - c.plane.point[2]};
        const double d = c.kind == ConstraintKind::plane_distance ? c.distance : 0.0;
        set_row(row, column, n, subdiv::dot(mp, n) - d);
        break;
      }
      case ConstraintKind::tangency: {
        const int column_u = weight_column(w.beta, value);
        set_row(row, column_u, n, subdiv::dot(value, n));
        const int column_v = weight_column(w.gamma, value);
        set_row(row + 1, column_v, n, subdiv::dot(value, n));
        break;
      }
    }
  }
  const int nodes = static_cast<int>(x.size());
  out.weights = Eigen::Map<const Eigen::SparseMatrix<double>>(
      nodes, columns, static_cast<Eigen::Index>(inner.size()), outer.data(), inner.data(),
      values.data());
  return out;
}

Linearisation ConstraintSet::linearise(const bspline::BSplineSurface& surface) const {
  Linearisation out = linearise_factored(surface);
  const int nodes = static_cast<int>(surface.control_points().size());
  // ∂G/∂x from the factored form: entry (r, 3k + c) = W(k, w_r) direction_r[c].
  std::vector<Eigen::Triplet<double>> entries;
  for (int r = 0; r < row_count(); ++r) {
    const int column = out.weight_of_row[static_cast<std::size_t>(r)];
    for (Eigen::SparseMatrix<double>::InnerIterator it(out.weights, column); it; ++it) {
      for (int d = 0; d < 3; ++d) {
        if (out.directions(r, d) != 0.0) {
          entries.emplace_back(r, 3 * static_cast<int>(it.row()) + d,
                               it.value() * out.directions(r, d));
        }
      }
    }
  }
  out.jacobian.resize(row_count(), 3 * nodes);
  out.jacobian.setFromTriplets(entries.begin(), entries.end());
  return out;
}

}  // namespace linea::fdm
