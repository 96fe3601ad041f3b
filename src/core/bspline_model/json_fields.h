// Reading fields of a parsed JSON model file, every failure naming the field (Error(parse_error)).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace linea::bspline_model {

using Json = nlohmann::ordered_json;

class JsonFields {
 public:
  explicit JsonFields(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(Status::parse_error, source_ + ": " + field + ": " + what);
  }

  const Json& member(const Json& object, const std::string& key, const std::string& path) const {
    if (!object.is_object()) fail(path.empty() ? "document" : path, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(join(path, key), "missing");
    return *it;
  }

  const Json& array(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = member(object, key, path);
    if (!value.is_array()) fail(join(path, key), "expected an array");
    return value;
  }

  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(field, "expected a finite number");
    return x;
  }
  double number(const Json& object, const std::string& key, const std::string& path) const {
    return number(member(object, key, path), join(path, key));
  }

  int32_t integer(const Json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, "expected an integer");
    const auto x = value.get<int64_t>();
    if (x < std::numeric_limits<int32_t>::min() || x > std::numeric_limits<int32_t>::max())
      fail(field, "does not fit a 32-bit integer");
    return static_cast<int32_t>(x);
  }
  int32_t integer(const Json& object, const std::string& key, const std::string& path) const {
    return integer(member(object, key, path), join(path, key));
  }

  bool boolean(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = member(object, key, path);
    if (!value.is_boolean()) fail(join(path, key), "expected true or false");
    return value.get<bool>();
  }

  std::string text(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = member(object, key, path);
    if (!value.is_string()) fail(join(path, key), "expected a string");
    return value.get<std::string>();
  }

  // One of `names` (its index), else a failure listing them.
  int choice(const Json& object, const std::string& key, const std::string& path,
             const std::vector<std::string>& names) const {
    const std::string value = text(object, key, path);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == value) return static_cast<int>(i);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    fail(join(path, key), "'" + value + "' is not one of " + list);
  }

  std::array<double, 3> point(const Json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 3) fail(field, "expected 3 coordinates [x, y, z]");
    return {number(value[0], field + "[0]"), number(value[1], field + "[1]"), number(value[2], field + "[2]")};
  }

  std::vector<std::array<double, 3>> points(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "expected an array of points");
    std::vector<std::array<double, 3>> out;
    for (std::size_t i = 0; i < value.size(); ++i) out.push_back(point(value[i], index(field, i)));
    return out;
  }

  std::vector<double> numbers(const Json& object, const std::string& key, const std::string& path) const {
    const Json& list = array(object, key, path);
    std::vector<double> out;
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(number(list[i], index(join(path, key), i)));
    return out;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

 private:
  std::string source_;
};

}  // namespace linea::bspline_model
