// A headless, deterministic software rasteriser: z-buffered triangles, Lambert shading, field maps, wireframes.
#include "core/render/rasteriser.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/analysis/mesh_checks.h"
#include "core/curves/vec3_ops.h"
#include "core/error.h"

namespace linea::render {

using curves::add;
using curves::add_scaled;
using curves::cross;
using curves::dot;
using curves::is_finite;
using curves::norm;
using curves::normalized;
using curves::scale;
using curves::sub;

namespace {

void check_inputs(const Scene& scene, const RenderOptions& options) {
  for (const auto& [name, side] : {std::pair<const char*, int>{"width", options.width},
                                   {"height", options.height}}) {
    if (side <= 0 || side > max_image_side) {
      throw Error(Status::invalid_argument, std::string(name) + ": " + std::to_string(side) +
                                                " is not in [1, " +
                                                std::to_string(max_image_side) + "]");
    }
  }
  analysis::check_polygon_mesh(scene.mesh, "mesh");
  if (scene.shading != Shading::plain || !scene.field.empty()) {
    analysis::check_vertex_field(scene.field, scene.mesh.vertex_count(), "field");
  }
  if (!std::isfinite(scene.field_range)) {
    throw Error(Status::invalid_argument, "field_range: is not finite");
  }
  if (scene.shading == Shading::stripes && !(scene.stripe_period > 0.0 && std::isfinite(scene.stripe_period))) {
    throw Error(Status::invalid_argument, "stripe_period: must be positive and finite");
  }
  if (!(options.ambient >= 0.0 && options.ambient <= 1.0)) {
    throw Error(Status::invalid_argument, "ambient: must be in [0, 1]");
  }
  if (!is_finite(options.light_direction)) {
    throw Error(Status::invalid_argument, "light_direction: is not finite");
  }
  const Wireframe& wire = scene.wireframe;
  if (wire.positions.size() % 3 != 0 || wire.edges.size() % 2 != 0) {
    throw Error(Status::invalid_argument,
                "wireframe: needs 3 coordinates per vertex and 2 indices per edge");
  }
  for (double c : wire.positions) {
    if (!std::isfinite(c)) throw Error(Status::invalid_argument, "wireframe.positions: not finite");
  }
  const auto wire_vertices = static_cast<int64_t>(wire.positions.size() / 3);
  for (int32_t v : wire.edges) {
    if (v < 0 || v >= wire_vertices) {
      throw Error(Status::invalid_argument, "wireframe.edges: index " + std::to_string(v) +
                                                " is not a wireframe vertex");
    }
  }
}

Vec3 point(const std::vector<double>& positions, std::size_t v) {
  return {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
}

// Area-weighted vertex normals of the fan-split polygons.
std::vector<Vec3> vertex_normals(const mesh::MeshData& mesh) {
  std::vector<Vec3> normals(mesh.vertex_count(), Vec3{0.0, 0.0, 0.0});
  std::size_t offset = 0;
  for (int32_t size : mesh.face_sizes) {
    const int32_t* loop = mesh.face_vertices.data() + offset;
    Vec3 n{0.0, 0.0, 0.0};
    const Vec3 p0 = point(mesh.positions, static_cast<std::size_t>(loop[0]));
    for (int32_t k = 1; k + 1 < size; ++k) {
      n = add(n, cross(sub(point(mesh.positions, static_cast<std::size_t>(loop[k])), p0),
                       sub(point(mesh.positions, static_cast<std::size_t>(loop[k + 1])), p0)));
    }
    for (int32_t k = 0; k < size; ++k) {
      auto& target = normals[static_cast<std::size_t>(loop[k])];
      target = add(target, n);
    }
    offset += static_cast<std::size_t>(size);
  }
  for (auto& n : normals) n = normalized(n);
  return normals;
}

uint8_t to_byte(double c) {
  return static_cast<uint8_t>(std::lround(255.0 * std::clamp(c, 0.0, 1.0)));
}

struct Frame {
  Image image;
  std::vector<double> inverse_depth;  // 1 / z per pixel; 0 is the background (infinitely far)

  void put(int x, int y, const Colour& c) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                               static_cast<std::size_t>(x));
    image.rgb[i] = to_byte(c[0]);
    image.rgb[i + 1] = to_byte(c[1]);
    image.rgb[i + 2] = to_byte(c[2]);
  }
};

struct Vertex {
  Vec3 eye;                    // eye-space position
  std::array<double, 2> px{};  // pixel position
  Vec3 normal;
  double field = 0.0;
};

class TriangleShader {
 public:
  TriangleShader(const Scene& scene, const RenderOptions& options, const Vec3& light)
      : scene_(scene), options_(options), light_(light),
        range_(scene.field_range > 0.0 ? scene.field_range : symmetric_range(scene.field)) {}

  Colour shade(const Vec3& normal, double field) const {
    if (scene_.shading == Shading::stripes) return stripe_colour(field, scene_.stripe_period);
    const Colour base =
        scene_.shading == Shading::field ? diverging_colour(field, range_) : options_.surface_colour;
    const double lambert = std::abs(dot(normalized(normal), light_));  // two-sided
    return scale(base, options_.ambient + (1.0 - options_.ambient) * lambert);
  }

 private:
  const Scene& scene_;
  const RenderOptions& options_;
  Vec3 light_;
  double range_;
};

void draw_triangle(const Vertex& a, const Vertex& b, const Vertex& c, const TriangleShader& shader,
                   Frame& frame) {
  const double area = (b.px[0] - a.px[0]) * (c.px[1] - a.px[1]) - (b.px[1] - a.px[1]) * (c.px[0] - a.px[0]);
  if (!(std::abs(area) > 1e-12)) return;  // edge-on or degenerate
  const int w = frame.image.width, h = frame.image.height;
  const auto lo = [](double v0, double v1, double v2) { return std::min({v0, v1, v2}); };
  const auto hi = [](double v0, double v1, double v2) { return std::max({v0, v1, v2}); };
  const int x0 = std::max(0, static_cast<int>(std::floor(lo(a.px[0], b.px[0], c.px[0]))));
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(hi(a.px[0], b.px[0], c.px[0]))));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo(a.px[1], b.px[1], c.px[1]))));
  const int y1 = std::min(h - 1, static_cast<int>(std::ceil(hi(a.px[1], b.px[1], c.px[1]))));
  const double inv_a = 1.0 / a.eye[2], inv_b = 1.0 / b.eye[2], inv_c = 1.0 / c.eye[2];
  for (int y = y0; y <= y1; ++y) {
    const double sy = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double sx = x + 0.5;
      // Barycentric weights from edge functions, normalised by the signed area.
      const double wa = ((b.px[0] - sx) * (c.px[1] - sy) - (b.px[1] - sy) * (c.px[0] - sx)) / area;
      const double wb = ((c.px[0] - sx) * (a.px[1] - sy) - (c.px[1] - sy) * (a.px[0] - sx)) / area;
      const double wc = 1.0 - wa - wb;
      if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
      const double inv_z = wa * inv_a + wb * inv_b + wc * inv_c;
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (!(inv_z > frame.inverse_depth[i])) continue;
      frame.inverse_depth[i] = inv_z;
      // Perspective-correct attributes: interpolate attribute / z, divide by 1 / z.
      const double pa = wa * inv_a / inv_z, pb = wb * inv_b / inv_z, pc = wc * inv_c / inv_z;
      const Vec3 normal = add(add(scale(a.normal, pa), scale(b.normal, pb)), scale(c.normal, pc));
      const double field = pa * a.field + pb * b.field + pc * c.field;
      frame.put(x, y, shader.shade(normal, field));
    }
  }
}

void draw_wireframe(const Wireframe& wire, const Projection& projection, double tolerance,
                    Frame& frame) {
  const int w = frame.image.width, h = frame.image.height;
  for (std::size_t e = 0; e + 1 < wire.edges.size(); e += 2) {
    const Vec3 ea = projection.to_eye(point(wire.positions, static_cast<std::size_t>(wire.edges[e])));
    const Vec3 eb = projection.to_eye(point(wire.positions, static_cast<std::size_t>(wire.edges[e + 1])));
    if (ea[2] <= 0.0 || eb[2] <= 0.0) continue;
    const auto pa = projection.to_pixel(ea), pb = projection.to_pixel(eb);
    const double steps = std::ceil(std::max(std::abs(pb[0] - pa[0]), std::abs(pb[1] - pa[1])));
    if (!(steps < 4.0 * max_image_side)) continue;  // absurdly long on screen: nearly behind the eye
    const int n = static_cast<int>(steps);
    for (int k = 0; k <= n; ++k) {
      const double t = n == 0 ? 0.0 : static_cast<double>(k) / n;
      const int x = static_cast<int>(std::floor(pa[0] + t * (pb[0] - pa[0])));
      const int y = static_cast<int>(std::floor(pa[1] + t * (pb[1] - pa[1])));
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      const double inv_z = (1.0 - t) / ea[2] + t / eb[2];  // 1 / z is linear in screen space
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (inv_z * (1.0 + tolerance) < frame.inverse_depth[i]) continue;  // hidden by the surface
      frame.put(x, y, wire.colour);
    }
  }
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  check_inputs(scene, options);
  const double aspect = static_cast<double>(options.width) / options.height;
  Camera camera = options.camera;
  if (options.auto_frame) {
    // Frame the wireframe too: a control mesh usually encloses its limit surface.
    std::vector<double> framed = scene.mesh.positions;
    framed.insert(framed.end(), scene.wireframe.positions.begin(), scene.wireframe.positions.end());
    camera = frame_bounding_sphere(options.camera, framed, aspect);
  }
  const Projection projection(camera, options.width, options.height);
  const Vec3 light = norm(options.light_direction) > 0.0 ? normalized(options.light_direction)
                                                         : scale(projection.view_direction(), -1.0);

  Frame frame;
  frame.image.width = options.width;
  frame.image.height = options.height;
  const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
  frame.image.rgb.resize(3 * pixels);
  frame.inverse_depth.assign(pixels, 0.0);
  for (int y = 0; y < options.height; ++y)
    for (int x = 0; x < options.width; ++x) frame.put(x, y, options.background);

  const std::vector<Vec3> normals = vertex_normals(scene.mesh);
  std::vector<Vertex> vertices(scene.mesh.vertex_count());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    vertices[v].eye = projection.to_eye(point(scene.mesh.positions, v));
    if (vertices[v].eye[2] > 0.0) vertices[v].px = projection.to_pixel(vertices[v].eye);
    vertices[v].normal = normals[v];
    if (!scene.field.empty()) vertices[v].field = scene.field[v];
  }
  const TriangleShader shader(scene, options, light);
  std::size_t offset = 0;
  for (int32_t size : scene.mesh.face_sizes) {
    const int32_t* loop = scene.mesh.face_vertices.data() + offset;
    offset += static_cast<std::size_t>(size);
    for (int32_t k = 1; k + 1 < size; ++k) {
      const Vertex& a = vertices[static_cast<std::size_t>(loop[0])];
      const Vertex& b = vertices[static_cast<std::size_t>(loop[k])];
      const Vertex& c = vertices[static_cast<std::size_t>(loop[k + 1])];
      if (a.eye[2] <= 0.0 || b.eye[2] <= 0.0 || c.eye[2] <= 0.0) continue;
      draw_triangle(a, b, c, shader, frame);
    }
  }
  draw_wireframe(scene.wireframe, projection, options.wire_depth_tolerance, frame);
  return std::move(frame.image);
}

}  // namespace linea::render
