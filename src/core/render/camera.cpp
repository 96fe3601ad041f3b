// A perspective pinhole camera, automatic framing of a bounding sphere, and projection to pixels.
#include "core/render/camera.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::render {

using curves::add_scaled;
using curves::cross;
using curves::dot;
using curves::is_finite;
using curves::norm;
using curves::normalized;
using curves::sub;

namespace {

constexpr double pi = 3.14159265358979323846;

void check_camera(const Camera& camera) {
  if (!is_finite(camera.position) || !is_finite(camera.target) || !is_finite(camera.up)) {
    throw Error(Status::invalid_argument, "camera: position, target and up must be finite");
  }
  const Vec3 view = sub(camera.target, camera.position);
  if (norm(view) == 0.0) throw Error(Status::invalid_argument, "camera: position equals target");
  if (norm(cross(view, camera.up)) <= 1e-12 * norm(view) * norm(camera.up)) {
    throw Error(Status::invalid_argument, "camera.up: is zero or parallel to the view direction");
  }
  const double fov = camera.field_of_view_degrees;
  if (!(fov > 0.0 && fov < 180.0)) {
    throw Error(Status::invalid_argument, "camera.field_of_view_degrees: " + std::to_string(fov) +
                                              " is not in (0, 180)");
  }
}

}  // namespace

Camera frame_bounding_sphere(const Camera& camera, const std::vector<double>& positions,
                             double aspect, double margin) {
  check_camera(camera);
  if (positions.size() < 3) throw Error(Status::invalid_argument, "positions: is empty");
  Vec3 lo{positions[0], positions[1], positions[2]}, hi = lo;
  for (std::size_t i = 0; i + 2 < positions.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], positions[i + k]);
      hi[k] = std::max(hi[k], positions[i + k]);
    }
  }
  const Vec3 centre = add_scaled(lo, sub(hi, lo), 0.5);
  double radius = 0.0;
  for (std::size_t i = 0; i + 2 < positions.size(); i += 3) {
    radius = std::max(radius, norm(sub({positions[i], positions[i + 1], positions[i + 2]}, centre)));
  }
  if (radius == 0.0) radius = 1.0;  // a single point: any scale shows it
  const double half_v = 0.5 * camera.field_of_view_degrees * pi / 180.0;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  const double half = std::min(half_v, half_h);
  const double distance = margin * radius / std::sin(half);
  Camera framed = camera;
  framed.target = centre;
  framed.position = add_scaled(centre, normalized(sub(camera.position, camera.target)), distance);
  return framed;
}

Projection::Projection(const Camera& camera, int width, int height) {
  check_camera(camera);
  position_ = camera.position;
  forward_ = normalized(sub(camera.target, camera.position));
  right_ = normalized(cross(forward_, camera.up));
  up_ = cross(right_, forward_);
  focal_ = 0.5 * height / std::tan(0.5 * camera.field_of_view_degrees * pi / 180.0);
  cx_ = 0.5 * width;
  cy_ = 0.5 * height;
}

Vec3 Projection::to_eye(const Vec3& p) const {
  const Vec3 d = sub(p, position_);
  return {dot(d, right_), dot(d, up_), dot(d, forward_)};
}

std::array<double, 2> Projection::to_pixel(const Vec3& eye) const {
  return {cx_ + focal_ * eye[0] / eye[2], cy_ - focal_ * eye[1] / eye[2]};
}

}  // namespace linea::render
