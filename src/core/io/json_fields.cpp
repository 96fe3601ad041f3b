// Reading fields of a parsed JSON document, every failure naming the field (Error(parse_error)).
#include "core/io/json_fields.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace linea::io {

void JsonFields::fail(const std::string& field, const std::string& what) const {
  throw Error(Status::parse_error, source_ + ": " + field + ": " + what);
}

const Json& JsonFields::member(const Json& object, const std::string& key, const std::string& path) const {
  if (!object.is_object()) fail(path.empty() ? "document" : path, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) fail(join(path, key), "missing");
  return *it;
}

const Json& JsonFields::array(const Json& object, const std::string& key, const std::string& path) const {
  const Json& value = member(object, key, path);
  if (!value.is_array()) fail(join(path, key), "expected an array");
  return value;
}

double JsonFields::number(const Json& value, const std::string& field) const {
  if (!value.is_number()) fail(field, "expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(field, "expected a finite number");
  return x;
}

double JsonFields::number(const Json& object, const std::string& key, const std::string& path) const {
  return number(member(object, key, path), join(path, key));
}

int32_t JsonFields::integer(const Json& value, const std::string& field) const {
  if (!value.is_number_integer()) fail(field, "expected an integer");
  const auto x = value.get<int64_t>();
  if (x < std::numeric_limits<int32_t>::min() || x > std::numeric_limits<int32_t>::max())
    fail(field, "does not fit a 32-bit integer");
  return static_cast<int32_t>(x);
}

int32_t JsonFields::integer(const Json& object, const std::string& key, const std::string& path) const {
  return integer(member(object, key, path), join(path, key));
}

bool JsonFields::boolean(const Json& object, const std::string& key, const std::string& path) const {
  const Json& value = member(object, key, path);
  if (!value.is_boolean()) fail(join(path, key), "expected true or false");
  return value.get<bool>();
}

std::string JsonFields::text(const Json& object, const std::string& key, const std::string& path) const {
  const Json& value = member(object, key, path);
  if (!value.is_string()) fail(join(path, key), "expected a string");
  return value.get<std::string>();
}

int JsonFields::choice(const Json& object, const std::string& key, const std::string& path,
                       const std::vector<std::string>& names) const {
  const std::string value = text(object, key, path);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == value) return static_cast<int>(i);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  fail(join(path, key), "'" + value + "' is not one of " + list);
}

std::array<double, 3> JsonFields::point(const Json& value, const std::string& field) const {
  if (!value.is_array() || value.size() != 3) fail(field, "expected 3 coordinates [x, y, z]");
  return {number(value[0], field + "[0]"), number(value[1], field + "[1]"), number(value[2], field + "[2]")};
}

std::vector<std::array<double, 3>> JsonFields::points(const Json& value, const std::string& field) const {
  if (!value.is_array()) fail(field, "expected an array of points");
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < value.size(); ++i) out.push_back(point(value[i], index(field, i)));
  return out;
}

std::vector<std::array<double, 3>> JsonFields::points(const Json& object, const std::string& key,
                                                      const std::string& path) const {
  // array() already names a member that is not an array ("expected an array").
  return points(array(object, key, path), join(path, key));
}

std::vector<double> JsonFields::numbers(const Json& object, const std::string& key, const std::string& path) const {
  const Json& list = array(object, key, path);
  std::vector<double> out;
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(number(list[i], index(join(path, key), i)));
  return out;
}

}  // namespace linea::io
