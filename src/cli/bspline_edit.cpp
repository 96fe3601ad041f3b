// `linea edit` on a B-spline model file: changes a character line's settings through the C API.
#include "bspline_edit.h"

#include <linea/linea.h>

#include <iostream>

#include "bspline_handle.h"
#include "bspline_history.h"
#include "charline_edit_spec.h"

namespace linea_cli {
namespace {

constexpr int exit_invalid = 1;  // the library refused the edit

}  // namespace

int run_bspline_edit(const ModelEdit& o) {
  BSplineHandle surface;
  open_bspline_model(o.model, surface);
  linea_bspline s = surface.get();
  if (!o.sets.empty()) {
    linea_charline_params stored;
    check(linea_bspline_feature_params(s, o.feature, &stored), "--feature");
    CharlineSpec spec = charline_spec_of(stored);
    apply_charline_settings(spec, o.sets);
    const linea_charline_params params = spec.params();
    linea_diagnostics list = nullptr;
    const linea_status status = linea_bspline_feature_set_params(s, o.feature, &params, nullptr, &list);
    if (status == LINEA_ERROR_INVALID_ARGUMENT && list != nullptr) {
      const std::string message = linea_last_error_message();
      linea_diagnostics_release(list);
      std::cerr << "linea: error: " << message << "\nlinea: error: feature " << o.feature
                << " was not changed; " << o.output << " was not written" << std::endl;
      return exit_invalid;
    }
    linea_diagnostics_release(list);
    check(status, "--set");
    print_settings_changed(std::cout, o);
  }
  apply_history_flags(s, o, linea_bspline_feature_suppress, linea_bspline_feature_delete);
  warn_failed(std::cerr, read_bspline_history(s));
  check(linea_bspline_save_model(s, o.output.c_str()), o.output);
  std::cout << "wrote " << o.output << '\n';
  return 0;
}

}  // namespace linea_cli
