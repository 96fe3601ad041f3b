// PNG encoding of an Image (stb_image_write), in memory or to a file.
#include "core/render/png_writer.h"

#include <fstream>

#include "core/error.h"

// Debian ships stb as headers only (libstb-dev), so the implementation is
// compiled here, in exactly one translation unit of the core.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace linea::render {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<uint8_t> encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0) {
    throw Error(Status::invalid_argument, "image: has size " + std::to_string(image.width) + " x " +
                                              std::to_string(image.height));
  }
  if (image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw Error(Status::invalid_argument, "image.rgb: does not hold 3 bytes per pixel");
  }
  std::vector<uint8_t> out;
  if (stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 3, image.rgb.data(),
                             3 * image.width) == 0) {
    throw Error(Status::internal_error, "image: PNG encoding failed");
  }
  return out;
}

void write_png(const Image& image, const std::string& path) {
  const std::vector<uint8_t> bytes = encode_png(image);
  std::ofstream file(path, std::ios::binary);
  if (!file) throw Error(Status::io_error, "path: cannot open '" + path + "' for writing");
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw Error(Status::io_error, "path: cannot write '" + path + "'");
}

}  // namespace linea::render
