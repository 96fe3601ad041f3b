// Owners of Linea's C handles, so every path out of a command releases them.
#pragma once

#include <linea/linea.h>

#include <memory>
#include <type_traits>

namespace linea_maya {

struct SurfaceRelease {
  void operator()(linea_surface s) const { linea_surface_release(s); }
};
struct EditRelease {
  void operator()(linea_edit e) const { linea_edit_release(e); }
};
struct DiagnosticsRelease {
  void operator()(linea_diagnostics d) const { linea_diagnostics_release(d); }
};

using SurfaceHandle = std::unique_ptr<std::remove_pointer_t<linea_surface>, SurfaceRelease>;
using EditHandle = std::unique_ptr<std::remove_pointer_t<linea_edit>, EditRelease>;
using DiagnosticsHandle = std::unique_ptr<std::remove_pointer_t<linea_diagnostics>, DiagnosticsRelease>;

}  // namespace linea_maya
