// Reading and writing control meshes (OBJ, PLY, OFF; STL for output only).
//
// Readers check syntax, counts, finiteness and that indices name existing
// vertices/faces, but leave topology (manifoldness, repeated vertices in a
// face, ...) to the mesh checker. Every failure throws linea::Error:
// Status::io_error when a file cannot be opened/read/written,
// Status::parse_error with "NAME:LINE: ..." for malformed content,
// Status::unsupported for unknown extensions and unsupported variants.
// Writers print doubles in their shortest round-trip form (std::to_chars), so
// write→read gives bit-identical coordinates; they throw Status::invalid_mesh
// for inconsistent MeshData. The stream writers leave stream failures in the
// stream's state; write_mesh turns them into Status::io_error.
#pragma once

#include <iosfwd>
#include <string>

#include "core/io/mesh_format.h"
#include "core/mesh/mesh_data.h"

namespace linea::io {

// Dispatch on the file extension (see format_from_path).
mesh::MeshData read_mesh(const std::string& path);
void write_mesh(const std::string& path, const mesh::MeshData& mesh);

// Wavefront OBJ with OpenSubdiv's "t" tags (crease, corner, hole,
// interpolateboundary). `name` is used in error messages.
mesh::MeshData read_obj(std::istream& in, const std::string& name);
void write_obj(std::ostream& out, const mesh::MeshData& mesh);

// Object File Format (OFF; the COFF/NOFF/STOFF variants are read too, their
// extra per-vertex values ignored).
mesh::MeshData read_off(std::istream& in, const std::string& name);
void write_off(std::ostream& out, const mesh::MeshData& mesh);

// PLY: ASCII, binary_little_endian and binary_big_endian.
mesh::MeshData read_ply(const std::string& path);
void write_ply(std::ostream& out, const mesh::MeshData& mesh);  // ASCII PLY

// Binary STL: polygons fan-triangulated, facet normals computed. Creases,
// corners and holes cannot be expressed in STL (nor in PLY/OFF) and are dropped.
void write_stl(std::ostream& out, const mesh::MeshData& mesh);

}  // namespace linea::io
