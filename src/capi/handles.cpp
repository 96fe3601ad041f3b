// Handle registry and thread-local error messages of the C ABI.
#include "capi/handles.h"

#include <mutex>
#include <unordered_map>

namespace linea::capi {
namespace {

const char* kind_name(HandleKind kind) {
  switch (kind) {
    case HandleKind::surface: return "linea_surface";
    case HandleKind::diagnostics: return "linea_diagnostics";
    case HandleKind::edit: return "linea_edit";
  }
  return "handle";
}

// The registry is the one piece of process-wide state: it must outlive every
// handle and be shared by all threads, so it is guarded by a mutex.
struct Registry {
  std::mutex mutex;
  std::unordered_map<const void*, HandleKind> live;
};

Registry& registry() {
  static Registry instance;
  return instance;
}

thread_local std::string last_error;

}  // namespace

void register_handle(const void* handle, HandleKind kind) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.live[handle] = kind;
}

void unregister_handle(const void* handle) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.live.erase(handle);
}

void check_handle(const void* handle, HandleKind kind, const char* parameter) {
  if (handle == nullptr)
    throw Error(Status::invalid_handle, std::string(parameter) + ": the handle is NULL");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.live.find(handle);
  if (it == r.live.end()) {
    throw Error(Status::invalid_handle, std::string(parameter) +
                                            ": not a live handle (released, or never created)");
  }
  if (it->second != kind) {
    throw Error(Status::invalid_handle, std::string(parameter) + ": the handle is a " +
                                            kind_name(it->second) + ", not a " + kind_name(kind));
  }
}

void set_error_message(const std::string& message) { last_error = message; }

void require_capacity(std::size_t capacity, std::size_t needed, const char* parameter,
                      const char* unit) {
  if (capacity < needed) {
    throw Error(Status::buffer_too_small, std::string(parameter) + ": " + std::to_string(needed) +
                                              " " + unit + " are needed but only " +
                                              std::to_string(capacity) + " fit");
  }
}

}  // namespace linea::capi

extern "C" {

LINEA_API const char* linea_last_error_message(void) {
  return linea::capi::last_error.c_str();
}

}
