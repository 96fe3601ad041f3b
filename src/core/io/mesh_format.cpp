// Maps file extensions to mesh formats.
#include "core/io/mesh_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.h"

namespace linea::io {

namespace {

const char* const kExpected = "(expected .obj, .ply, .off, .stl)";

}  // namespace

MeshFormat format_from_path(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension.empty()) {
    throw Error(Status::unsupported, "mesh file '" + path + "' has no extension " + kExpected);
  }
  std::string lower = extension;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".obj") return MeshFormat::obj;
  if (lower == ".ply") return MeshFormat::ply;
  if (lower == ".off") return MeshFormat::off;
  if (lower == ".stl") return MeshFormat::stl;
  throw Error(Status::unsupported,
              "unknown mesh file extension '" + extension + "' in '" + path + "' " + kExpected);
}

const char* format_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::obj:
      return ".obj";
    case MeshFormat::ply:
      return ".ply";
    case MeshFormat::off:
      return ".off";
    case MeshFormat::stl:
      return ".stl";
  }
  return "";
}

}  // namespace linea::io
