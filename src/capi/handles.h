// Handle bookkeeping and the error firewall every C entry point goes through.
#pragma once

#include <linea/linea.h>

#include <array>
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <vector>
#include <new>
#include <string>

#include "core/error.h"
#include "core/bspline/bspline_surface.h"
#include "core/bspline_model/bspline_model.h"
#include "core/mesh/region_edit.h"
#include "core/model/feature_model.h"
#include "core/subdiv/surface.h"
#include "core/sweep/diagnostic.h"

// The structs behind the opaque handles of linea.h.
// The arrays linea_surface_feature_params() hands out, owned by the surface.
struct linea_params_storage {
  std::vector<double> section_points, directrix_curve;
  std::vector<int32_t> directrix;
  std::vector<linea_portion> portions;
};

// The arrays linea_bspline_feature_params() and linea_surface_feature_charline_params() hands out, owned by the surface.
struct linea_charline_storage {
  std::vector<std::vector<double>> target_points, initial_points, limiting_points;
  std::vector<linea_charline_target> extra_targets;
  std::vector<linea_charline_limiting> extra_limiting;
};

// `model` is the history that made `surface` (empty until the first
// feature or control-point edit); calls that edit the surface go through it.
struct linea_surface_t {
  linea::subdiv::Surface surface;
  linea::model::FeatureModel model{};
  linea_params_storage params_storage{};
  linea_charline_storage charline_storage{};  // a character-line entry's params, handed out
};

// `model` is the history that made `surface` (empty until the first
// character line or control-point move); calls that change it go through it.
// `surface` has a scratch slot (BSplineSurface::keep_scratch) where the
// character-line solver keeps its large buffers between calls: safe because
// a handle is used by one thread at a time (docs/c-api.md).
struct linea_bspline_t {
  linea::bspline::BSplineSurface surface;
  linea::bspline_model::BSplineModel model{};
  linea_charline_storage params_storage{};
};

struct linea_diagnostics_t {
  std::vector<linea::sweep::Diagnostic> items;
};

// An edit with what a host needs to apply it: the positions and loops of
// what was added, read off the surface right after the insertion.
struct linea_edit_t {
  linea::mesh::TopologyEdit edit;
  std::vector<std::array<double, 3>> added_positions;
  std::vector<std::vector<int32_t>> added_loops;
  std::size_t influence_faces = 0;
  double insert_ms = 0.0;
  int32_t insertion_level = 0;
  int32_t directrix_embedding = 0;  // a LINEA_DIRECTRIX_* value, 0 when the edit is no sweep insertion
};

namespace linea::capi {

enum class HandleKind { surface, diagnostics, edit, bspline };

// Live handles are registered so that a released, foreign or wrong-kind
// pointer is answered with a status instead of being dereferenced.
void register_handle(const void* handle, HandleKind kind);
void unregister_handle(const void* handle);
// Throws Error(invalid_handle) naming `parameter` unless `handle` is live and of `kind`.
void check_handle(const void* handle, HandleKind kind, const char* parameter);

inline linea_surface_t& surface_of(linea_surface handle, const char* parameter = "surface") {
  check_handle(handle, HandleKind::surface, parameter);
  return *handle;
}

inline linea_bspline_t& bspline_of(linea_bspline handle, const char* parameter = "surface") {
  check_handle(handle, HandleKind::bspline, parameter);
  return *handle;
}

inline linea_diagnostics_t& diagnostics_of(linea_diagnostics handle) {
  check_handle(handle, HandleKind::diagnostics, "diagnostics");
  return *handle;
}

inline linea_edit_t& edit_of(linea_edit handle) {
  check_handle(handle, HandleKind::edit, "edit");
  return *handle;
}

// Registers a freshly made handle and hands it out; nothing leaks on failure.
template <typename T, typename Handle>
void publish(std::unique_ptr<T> object, HandleKind kind, Handle* out) {
  register_handle(object.get(), kind);
  *out = object.release();
}

// A handle made and registered before the operation it reports changes
// anything, and handed out after it without allocating (so that running out
// of memory cannot leave a changed surface with no handle to show for it);
// unregistered and deleted when never handed out.
template <typename T>
class PendingHandle {
 public:
  PendingHandle() = default;
  PendingHandle(std::unique_ptr<T> object, HandleKind kind) {
    if (!object) return;
    register_handle(object.get(), kind);
    object_ = std::move(object);
  }
  PendingHandle(PendingHandle&& other) noexcept : object_(std::move(other.object_)) {}
  PendingHandle& operator=(PendingHandle&& other) noexcept {
    if (this != &other) {
      drop();
      object_ = std::move(other.object_);
    }
    return *this;
  }
  ~PendingHandle() { drop(); }
  T* get() const noexcept { return object_.get(); }
  template <typename Handle>
  void publish(Handle* out) noexcept {
    if (object_ && out) *out = object_.release();
  }

 private:
  void drop() noexcept {
    if (object_) unregister_handle(object_.get());
    object_.reset();
  }

  std::unique_ptr<T> object_;
};

// Copy into the thread-local buffer without allocating: they run in the
// firewall's handlers, where a bad_alloc would escape a noexcept function.
void set_error_message(const char* message) noexcept;
void set_error_message(const char* prefix, const char* message) noexcept;
inline void set_error_message(const std::string& message) { set_error_message(message.c_str()); }

// Throws Error(invalid_argument) when a required pointer is NULL.
inline void require(const void* pointer, const char* parameter) {
  if (pointer == nullptr)
    throw Error(Status::invalid_argument, std::string(parameter) + ": must not be NULL");
}

// The value of an enum field as the caller stored it. Loading an enum
// object that holds a value outside its enumerators is undefined behaviour,
// so the bytes are read as an integer before they are checked.
template <typename Enum>
int32_t enum_value(const Enum& field) {
  static_assert(sizeof(Enum) == sizeof(int32_t), "C enums are int-sized");
  int32_t value = 0;
  std::memcpy(&value, &field, sizeof(value));
  return value;
}

// Copies a filled output struct into the caller's, which may come from an
// older, smaller header: only the caller's struct_size bytes are written.
template <typename Struct>
void copy_out(Struct* out, Struct filled) {
  const std::size_t size = std::min(out->struct_size, sizeof(Struct));
  filled.struct_size = size;
  std::memcpy(static_cast<void*>(out), &filled, size);
}

// Throws Error(buffer_too_small) when `capacity` < `needed`.
void require_capacity(std::size_t capacity, std::size_t needed, const char* parameter,
                      const char* unit);

// Runs `body`, turning every exception into a status and a thread-local message.
template <typename Body>
linea_status guarded(Body&& body) noexcept {
  try {
    body();
    return LINEA_OK;
  } catch (const Error& error) {
    set_error_message(error.what());
    return static_cast<linea_status>(error.status());
  } catch (const std::bad_alloc&) {
    set_error_message("out of memory: the operation was abandoned and nothing changed");
    return LINEA_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& error) {
    set_error_message("internal error: ", error.what());
    return LINEA_ERROR_INTERNAL;
  } catch (...) {
    set_error_message("internal error: unknown exception");
    return LINEA_ERROR_INTERNAL;
  }
}

}  // namespace linea::capi
