// A perspective pinhole camera, automatic framing of a bounding sphere, and projection to pixels.
#pragma once

#include <array>
#include <vector>

namespace linea::render {

using Vec3 = std::array<double, 3>;

struct Camera {
  Vec3 position{3.0, -4.0, 2.5};
  Vec3 target{0.0, 0.0, 0.0};
  Vec3 up{0.0, 0.0, 1.0};
  double field_of_view_degrees = 35.0;  // vertical
};

// The camera looking along the same direction (position -> target) at the
// bounding sphere of `positions` (3 doubles per point: centre of the bounding
// box, radius to the farthest point), far enough that the sphere fills the
// narrower field of view with `margin` (1.1: 10 % free) to spare.
Camera frame_bounding_sphere(const Camera& camera, const std::vector<double>& positions,
                             double aspect, double margin = 1.1);

// Eye space of a camera: x right, y up, z along the view direction (depth).
class Projection {
 public:
  // Throws Error naming "camera" for a degenerate camera or field of view.
  Projection(const Camera& camera, int width, int height);
  Vec3 to_eye(const Vec3& p) const;
  // Pixel coordinates (x right, y down; pixel centres at +0.5) of an eye-space point with z > 0.
  std::array<double, 2> to_pixel(const Vec3& eye) const;
  const Vec3& view_direction() const { return forward_; }

 private:
  Vec3 position_{}, right_{}, up_{}, forward_{};
  double focal_ = 1.0;  // pixels per unit of x / z
  double cx_ = 0.0, cy_ = 0.0;
};

}  // namespace linea::render
