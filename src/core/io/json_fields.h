// Reading fields of a parsed JSON document, every failure naming the field (Error(parse_error)).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace linea::io {

using Json = nlohmann::ordered_json;

// The model files (surface and B-spline) read their fields through this, so
// that a malformed field gives the same sentence in both: "SOURCE: FIELD: what".
// A field is named by its path in the document ("features[2].scaling.k");
// `path` is the object's path ("" for the document), `key` the member's name.
class JsonFields {
 public:
  explicit JsonFields(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const;

  const Json& member(const Json& object, const std::string& key, const std::string& path) const;
  const Json& array(const Json& object, const std::string& key, const std::string& path) const;

  double number(const Json& value, const std::string& field) const;
  double number(const Json& object, const std::string& key, const std::string& path) const;

  int32_t integer(const Json& value, const std::string& field) const;
  int32_t integer(const Json& object, const std::string& key, const std::string& path) const;

  bool boolean(const Json& object, const std::string& key, const std::string& path) const;
  std::string text(const Json& object, const std::string& key, const std::string& path) const;

  // One of `names` (its index), else a failure listing them.
  int choice(const Json& object, const std::string& key, const std::string& path,
             const std::vector<std::string>& names) const;

  std::array<double, 3> point(const Json& value, const std::string& field) const;
  std::vector<std::array<double, 3>> points(const Json& value, const std::string& field) const;
  std::vector<std::array<double, 3>> points(const Json& object, const std::string& key,
                                            const std::string& path) const;

  std::vector<double> numbers(const Json& object, const std::string& key, const std::string& path) const;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

 private:
  std::string source_;
};

}  // namespace linea::io
