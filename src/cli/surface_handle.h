// RAII owner of a linea_surface, and the status check that turns a failed C call into an exception.
#pragma once

#include <linea/linea.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace linea_cli {

// A failed Linea call: the status and linea_last_error_message() captured at once,
// because the message is only valid until the next Linea call on this thread.
class LineaError : public std::runtime_error {
 public:
  LineaError(linea_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  linea_status status() const { return status_; }

 private:
  linea_status status_;
};

// Throws LineaError for any status but LINEA_OK. The library's message names the
// parameter at fault; @p context (e.g. a file name) is put in front only when the
// message does not already mention it, so the user sees it exactly once.
inline void check(linea_status status, const std::string& context = {}) {
  if (status == LINEA_OK) return;
  std::string message = linea_last_error_message();
  if (message.empty()) message = linea_status_name(status);
  if (!context.empty() && message.find(context) == std::string::npos)
    message = context + ": " + message;
  throw LineaError(status, message);
}

// Owns one linea_surface: released exactly once, movable, not copyable.
class SurfaceHandle {
 public:
  SurfaceHandle() = default;
  explicit SurfaceHandle(linea_surface surface) : surface_(surface) {}
  SurfaceHandle(const SurfaceHandle&) = delete;
  SurfaceHandle& operator=(const SurfaceHandle&) = delete;
  SurfaceHandle(SurfaceHandle&& other) noexcept
      : surface_(std::exchange(other.surface_, nullptr)) {}
  SurfaceHandle& operator=(SurfaceHandle&& other) noexcept {
    if (this != &other) {
      linea_surface_release(surface_);
      surface_ = std::exchange(other.surface_, nullptr);
    }
    return *this;
  }
  ~SurfaceHandle() { linea_surface_release(surface_); }

  linea_surface get() const { return surface_; }
  explicit operator bool() const { return surface_ != nullptr; }

  // Loads a mesh file; the error message names @p path.
  static SurfaceHandle from_file(const std::string& path, const linea_surface_options* options) {
    linea_surface surface = nullptr;
    check(linea_surface_create_from_file(path.c_str(), options, &surface), path);
    return SurfaceHandle(surface);
  }

 private:
  linea_surface surface_ = nullptr;
};

}  // namespace linea_cli
