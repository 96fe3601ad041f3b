// linea_surface_info as aligned text lines and as JSON, for `linea info` and the demo.
#pragma once

#include <linea/linea.h>

#include <nlohmann/json.hpp>
#include <ostream>

namespace linea_cli {

void print_info(std::ostream& out, const linea_surface_info& info);
nlohmann::ordered_json info_to_json(const linea_surface_info& info);

}  // namespace linea_cli
