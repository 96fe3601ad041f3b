// ConstraintSet: geometric constraints at surface points, linear in the control points.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/bspline/bspline_surface.h"
#include "core/subdiv/vec3.h"

namespace linea::fdm {

using Vec3 = subdiv::Vec3;

// A reference plane through `point` with normal `normal` (stored unit
// length, so a plane distance is a true distance).
struct Plane {
  Vec3 point{};
  Vec3 normal{0.0, 0.0, 1.0};
};

enum class ConstraintKind {
  position,        // P(u, v) = target                      (3 rows: x, y, z)
  on_plane,        // (P − M)·N = 0                          (1 row)
  plane_distance,  // (P − M)·N = d                          (1 row)
  tangency,        // Pu·N = 0 and Pv·N = 0                  (2 rows)
};

// One constraint at the surface point (u, v). `name` is optional and only
// used in messages (e.g. "target line 1, point 4").
struct Constraint {
  ConstraintKind kind = ConstraintKind::position;
  double u = 0.0;
  double v = 0.0;
  Vec3 target{};          // position
  Plane plane{};          // on_plane, plane_distance, tangency (only the normal)
  double distance = 0.0;  // plane_distance
  std::string name;
};

// The constraint vector G and its Jacobian at the current control net.
// jacobian is nG x 3nn over ALL control-point coordinates: column 3k + c is
// coordinate c (x, y, z) of node k.
//
// Every row also comes in the factored form of the seed's dot products
// (Gi = PM·N, Pu·N, ...): row r is  directions.row(r) · Σ_k W(k, w_r) x_k
// with w_r = weight_of_row[r], W = weights (nn x m, one column per basis
// combination: α of a point, β or γ of a tangency). A position constraint's
// three rows share one column (directions x, y, z). The solver works on the
// m columns of W instead of the 3 nG columns of the Jacobian: m Dl⁻¹ solves
// instead of 3 nG.
struct Linearisation {
  Eigen::VectorXd residuals;
  Eigen::SparseMatrix<double> jacobian;
  Eigen::SparseMatrix<double> weights;
  std::vector<int> weight_of_row;
  Eigen::MatrixX3d directions;
};

// An ordered list of constraints; their rows are stacked in order. With the
// parametric points (u, v) and the planes fixed, every row is linear in the
// control points (P = Σ αk xk, Pu = Σ βk xk, Pv = Σ γk xk), so G(x) =
// jacobian · x − b exactly; the interface still evaluates "at the current
// net" so that sliding points or moving normals can relinearise later.
//
// Errors: Error(Status::invalid_argument) "constraint K (...): ..." for
// non-finite inputs or a zero normal (at add time) and, from linearise(),
// the surface's own parameter errors prefixed the same way (out_of_range
// for (u, v) outside the domain).
class ConstraintSet {
 public:
  // Each add returns the index of the new constraint.
  int add_position(double u, double v, const Vec3& target, std::string name = {});
  int add_on_plane(double u, double v, const Plane& plane, std::string name = {});
  int add_plane_distance(double u, double v, const Plane& plane, double distance,
                         std::string name = {});
  int add_tangency(double u, double v, const Plane& plane, std::string name = {});

  int size() const { return static_cast<int>(constraints_.size()); }
  bool empty() const { return constraints_.empty(); }
  const Constraint& operator[](int k) const { return constraints_[static_cast<std::size_t>(k)]; }
  const std::vector<Constraint>& constraints() const { return constraints_; }

  int row_count() const { return static_cast<int>(row_owner_.size()); }
  int first_row(int k) const { return first_row_[static_cast<std::size_t>(k)]; }
  int rows_of(int k) const;
  int constraint_of_row(int row) const { return row_owner_[static_cast<std::size_t>(row)]; }

  // "constraint 2 (position at (u, v) = (0.5, 0.5))", with the name if any.
  std::string describe(int k) const;
  // describe() plus the row: "..., row z" / "row Pu·N" / "" for 1-row kinds.
  std::string describe_row(int row) const;

  Linearisation linearise(const bspline::BSplineSurface& surface) const;
  // The same without `jacobian` (left empty): the residuals and the factored
  // form, all the solver uses.
  Linearisation linearise_factored(const bspline::BSplineSurface& surface) const;

 private:
  int add(Constraint constraint);

  std::vector<Constraint> constraints_;
  std::vector<int> first_row_;
  std::vector<int> row_owner_;
};

// Rows per constraint of each kind.
int row_count(ConstraintKind kind);
const char* kind_name(ConstraintKind kind);

}  // namespace linea::fdm
