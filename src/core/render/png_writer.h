// PNG encoding of an Image (stb_image_write), in memory or to a file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/render/image.h"

namespace linea::render {

// The PNG bytes of `image`; deterministic (same image, same bytes).
std::vector<uint8_t> encode_png(const Image& image);
// Writes encode_png(image) to `path`; throws Error(io_error) naming the path.
void write_png(const Image& image, const std::string& path);

}  // namespace linea::render
