// Handle bookkeeping and the error firewall every C entry point goes through.
#pragma once

#include <linea/linea.h>

#include <cstddef>
#include <new>
#include <string>

#include "core/error.h"
#include "core/subdiv/surface.h"

// The structs behind the opaque handles of linea.h.
struct linea_surface_t {
  linea::subdiv::Surface surface;
};

namespace linea::capi {

enum class HandleKind { surface };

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

void set_error_message(const std::string& message);

// Throws Error(invalid_argument) when a required pointer is NULL.
inline void require(const void* pointer, const char* parameter) {
  if (pointer == nullptr)
    throw Error(Status::invalid_argument, std::string(parameter) + ": must not be NULL");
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
    set_error_message(std::string("internal error: ") + error.what());
    return LINEA_ERROR_INTERNAL;
  } catch (...) {
    set_error_message("internal error: unknown exception");
    return LINEA_ERROR_INTERNAL;
  }
}

}  // namespace linea::capi
