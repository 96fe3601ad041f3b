// A headless, deterministic software rasteriser: z-buffered triangles, Lambert shading, field maps, wireframes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/mesh_data.h"
#include "core/render/camera.h"
#include "core/render/colour_map.h"
#include "core/render/image.h"

namespace linea::render {

enum class Shading {
  plain,    // surface_colour, Lambert + ambient
  field,    // per-vertex field through diverging_colour, Lambert + ambient
  stripes,  // per-vertex field as periodic black/white bands, unlit (isophote stripes)
};

// Edges drawn over the surface with a depth test (e.g. the control mesh).
struct Wireframe {
  std::vector<double> positions;  // 3 per vertex
  std::vector<int32_t> edges;     // 2 vertex indices per edge
  Colour colour{0.0, 0.0, 0.0};
};

struct Scene {
  mesh::MeshData mesh;        // polygons (fan-split into triangles); creases etc. ignored
  std::vector<double> field;  // one value per mesh vertex; needed by field and stripes
  Shading shading = Shading::plain;
  double field_range = 0.0;   // > 0: colours span [-range, range]; otherwise max |field|
  double stripe_period = 0.1;
  Wireframe wireframe;
};

struct RenderOptions {
  int width = 640;
  int height = 480;
  Camera camera;
  bool auto_frame = true;  // keep the camera's direction, fit the bounding sphere of mesh and wireframe
  Colour background{1.0, 1.0, 1.0};
  Colour surface_colour{0.8, 0.8, 0.8};
  double ambient = 0.25;          // in [0, 1]: the rest is Lambert
  Vec3 light_direction{0, 0, 0};  // towards the light; zero: a headlight (from the eye)
  // A wire point is drawn when not farther than the surface by this fraction of its depth:
  // control edges lie slightly off the limit surface.
  double wire_depth_tolerance = 0.01;
};

// The largest width or height accepted (keeps buffers within reason).
constexpr int max_image_side = 16384;

// Renders the scene. Same scene and options give the same image: one thread,
// fixed order, no randomness. Triangles with a vertex behind the eye are
// skipped (auto framing keeps everything in front). Two-sided lighting.
// Throws Error(invalid_argument) naming the offending parameter.
Image render(const Scene& scene, const RenderOptions& options);

}  // namespace linea::render
