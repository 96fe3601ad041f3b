// Handle registry and thread-local error messages of the C ABI.
#include "capi/handles.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <unordered_map>

namespace linea::capi {
namespace {

const char* kind_name(HandleKind kind) {
  switch (kind) {
    case HandleKind::surface: return "linea_surface";
    case HandleKind::diagnostics: return "linea_diagnostics";
    case HandleKind::edit: return "linea_edit";
    case HandleKind::bspline: return "linea_bspline";
  }
  return "handle";
}

// The registry is the one piece of process-wide state: it must outlive every
// handle and be shared by all threads, so it is guarded by a mutex.
struct Registry {
  std::mutex mutex;
  std::unordered_map<const void*, HandleKind> live;
};

// Never destroyed: a host may release handles from its own static
// destructors, which can run after ours would have.
Registry& registry() {
  static Registry* instance = new Registry;
  return *instance;
}

// A plain buffer, not a std::string: it has no destructor, so a failing
// call made while threads or the process shut down still finds it intact.
constexpr std::size_t max_message = 2048;
thread_local char last_error[max_message] = "";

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

void set_error_message(const char* prefix, const char* message) noexcept {
  std::size_t n = 0;
  for (const char* part : {prefix, message})
    for (; part != nullptr && *part != '\0' && n < max_message - 1; ++part) last_error[n++] = *part;
  last_error[n] = '\0';
}

void set_error_message(const char* message) noexcept { set_error_message(nullptr, message); }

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

LINEA_API const char* linea_last_error_message(void) { return linea::capi::last_error; }

}
