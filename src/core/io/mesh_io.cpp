// read_mesh / write_mesh: open the file and dispatch on its extension.
#include "core/io/mesh_io.h"

#include <cerrno>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/io/io_errors.h"
#include "core/io/writer_checks.h"

namespace linea::io {

namespace {

std::ifstream open_for_reading(const std::string& path) {
  // A directory opens fine on POSIX and only fails on read; say it plainly.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) detail::throw_open_error(path, false, EISDIR);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) detail::throw_open_error(path, false, errno);
  return in;
}

const char* format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::obj:
      return "OBJ";
    case MeshFormat::ply:
      return "PLY";
    case MeshFormat::off:
      return "OFF";
    case MeshFormat::stl:
      return "STL";
  }
  return "mesh";
}

}  // namespace

mesh::MeshData read_mesh(const std::string& path) {
  const MeshFormat format = format_from_path(path);
  switch (format) {
    case MeshFormat::obj: {
      std::ifstream in = open_for_reading(path);
      return read_obj(in, path);
    }
    case MeshFormat::off: {
      std::ifstream in = open_for_reading(path);
      return read_off(in, path);
    }
    case MeshFormat::ply:
      open_for_reading(path);  // same open errors as the other formats
      return read_ply(path);
    case MeshFormat::stl:
      break;
  }
  throw Error(Status::unsupported,
              "cannot read '" + path +
                  "': STL files can only be written (STL stores loose triangles, without "
                  "shared vertices or creases); use .obj, .ply or .off");
}

void write_mesh(const std::string& path, const mesh::MeshData& mesh) {
  const MeshFormat format = format_from_path(path);
  // Checked before opening, so an unwritable mesh does not clobber an existing file.
  detail::check_writable(mesh, format_name(format));
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) detail::throw_open_error(path, true, errno);
  switch (format) {
    case MeshFormat::obj:
      write_obj(out, mesh);
      break;
    case MeshFormat::ply:
      write_ply(out, mesh);
      break;
    case MeshFormat::off:
      write_off(out, mesh);
      break;
    case MeshFormat::stl:
      write_stl(out, mesh);
      break;
  }
  errno = 0;
  out.flush();
  if (!out) detail::throw_write_error(path, errno);
  out.close();
  if (out.fail()) detail::throw_write_error(path, errno);
}

}  // namespace linea::io
