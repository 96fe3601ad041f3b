// Writing a JSON document to a file, with an error that names the file.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace linea_cli {

// Writes @p json indented by 2, with a final newline; throws std::runtime_error on failure.
void write_json_file(const std::filesystem::path& path, const nlohmann::ordered_json& json);

}  // namespace linea_cli
