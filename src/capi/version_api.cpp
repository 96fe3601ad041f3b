// Version and status-name entry points of the C ABI.
#include <linea/linea.h>

#include "capi/handles.h"

#define LINEA_STRINGIFY_(x) #x
#define LINEA_STRINGIFY(x) LINEA_STRINGIFY_(x)

extern "C" {

LINEA_API const char* linea_version(void) {
  return LINEA_STRINGIFY(LINEA_VERSION_MAJOR) "." LINEA_STRINGIFY(
      LINEA_VERSION_MINOR) "." LINEA_STRINGIFY(LINEA_VERSION_PATCH);
}

LINEA_API int32_t linea_version_number(void) { return LINEA_VERSION_NUMBER; }

LINEA_API const char* linea_status_name(linea_status status) {
  // A C caller may pass any int; reading it as the enum would be undefined behaviour.
  switch (linea::capi::enum_value(status)) {
    case LINEA_OK: return "LINEA_OK";
    case LINEA_ERROR_INVALID_ARGUMENT: return "LINEA_ERROR_INVALID_ARGUMENT";
    case LINEA_ERROR_INVALID_HANDLE: return "LINEA_ERROR_INVALID_HANDLE";
    case LINEA_ERROR_INVALID_MESH: return "LINEA_ERROR_INVALID_MESH";
    case LINEA_ERROR_IO: return "LINEA_ERROR_IO";
    case LINEA_ERROR_PARSE: return "LINEA_ERROR_PARSE";
    case LINEA_ERROR_UNSUPPORTED: return "LINEA_ERROR_UNSUPPORTED";
    case LINEA_ERROR_BUFFER_TOO_SMALL: return "LINEA_ERROR_BUFFER_TOO_SMALL";
    case LINEA_ERROR_OUT_OF_RANGE: return "LINEA_ERROR_OUT_OF_RANGE";
    case LINEA_ERROR_OUT_OF_MEMORY: return "LINEA_ERROR_OUT_OF_MEMORY";
    case LINEA_ERROR_CANCELLED: return "LINEA_ERROR_CANCELLED";
    case LINEA_ERROR_INTERNAL: return "LINEA_ERROR_INTERNAL";
  }
  return "LINEA_STATUS_UNKNOWN";
}

}
