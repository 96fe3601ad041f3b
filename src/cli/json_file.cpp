// Writing a JSON document to a file, with an error that names the file.
#include "json_file.h"

#include <fstream>
#include <stdexcept>

namespace linea_cli {

void write_json_file(const std::filesystem::path& path, const nlohmann::ordered_json& json) {
  std::ofstream file(path);
  file << json.dump(2) << '\n';
  file.close();
  if (!file) throw std::runtime_error(path.string() + ": cannot write the report");
}

}  // namespace linea_cli
