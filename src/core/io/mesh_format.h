// The mesh file formats Linea knows and how a file name selects one.
#pragma once

#include <string>

namespace linea::io {

enum class MeshFormat { obj, ply, off, stl };

// Picks the format from the extension (case-insensitive); throws
// Status::unsupported for a missing or unknown extension.
MeshFormat format_from_path(const std::string& path);

// The lower-case extension with its dot, e.g. ".obj".
const char* format_extension(MeshFormat format);

}  // namespace linea::io
