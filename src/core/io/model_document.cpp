// The frame both model files share: format and version check, the entry list, writing the file.
#include "core/io/model_document.h"

#include <fstream>

#include "core/error.h"

namespace linea::io {

Json parse_model_document(const std::string& text, const std::string& source, const char* format, int32_t version) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw Error(Status::parse_error, source + ": not JSON: " + error.what());
  }
  const JsonFields r(source);
  if (!doc.is_object()) r.fail("document", "expected a JSON object");
  if (r.text(doc, "format", "") != format) r.fail("format", std::string("expected \"") + format + "\"");
  const int32_t found = r.integer(doc, "version", "");
  if (found != version)
    throw Error(Status::unsupported, source + ": version: " + std::to_string(found) +
                                         " is not supported (this Linea reads version " + std::to_string(version) +
                                         ")");
  return doc;
}

std::string model_text(const char* format, int32_t version, const std::vector<std::pair<const char*, Json>>& fields,
                       int32_t next_id, std::size_t count, const std::function<Json(std::size_t)>& entry) {
  std::string out = "{\n";
  out += "\"format\": " + Json(format).dump() + ",\n";
  out += "\"version\": " + std::to_string(version) + ",\n";
  for (const auto& [key, value] : fields) out += "\"" + std::string(key) + "\": " + value.dump() + ",\n";
  out += "\"next_id\": " + std::to_string(next_id) + ",\n";
  out += "\"features\": [";
  for (std::size_t i = 0; i < count; ++i) out += std::string(i == 0 ? "\n" : ",\n") + entry(i).dump();
  out += count == 0 ? "]\n}\n" : "\n]\n}\n";
  return out;
}

void write_model_text(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw Error(Status::io_error, path + ": cannot open for writing");
  file << text;
  file.close();
  if (!file) throw Error(Status::io_error, path + ": cannot write");
}

}  // namespace linea::io
