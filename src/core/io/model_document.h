// The frame both model files share: format and version check, the entry list, writing the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <unordered_set>
#include <vector>

#include "core/io/json_fields.h"

namespace linea::io {

// The parsed document, checked to be an object whose "format" is @p format and
// whose "version" is @p version: Error(parse_error) naming the field, or
// Error(unsupported) for another version.
Json parse_model_document(const std::string& text, const std::string& source, const char* format, int32_t version);

// The document's "features", each read by `read_entry(r, json, "features[i]")`;
// an id must not repeat and must lie below @p next_id.
template <typename Entry, typename ReadEntry>
std::vector<Entry> read_entries(const JsonFields& r, const Json& doc, int32_t next_id, ReadEntry read_entry) {
  const Json& features = r.array(doc, "features", "");
  std::vector<Entry> entries;
  std::unordered_set<int32_t> ids;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const std::string path = JsonFields::index("features", i);
    entries.push_back(read_entry(r, features[i], path));
    if (!ids.insert(entries.back().id).second) r.fail(path + ".id", "repeats the id of an earlier entry");
    if (entries.back().id >= next_id) r.fail(path + ".id", "must be below next_id");
  }
  return entries;
}

// The model file's text: "format", "version", then @p fields in their order, "next_id"
// and "features" (@p count entries, entry i as `entry(i)`). One top-level field per
// line and one entry per line: the history reads (and diffs) line by line while the
// base stays compact.
std::string model_text(const char* format, int32_t version, const std::vector<std::pair<const char*, Json>>& fields,
                       int32_t next_id, std::size_t count, const std::function<Json(std::size_t)>& entry);

// Writes @p text to @p path: Error(io_error) "PATH: cannot open for writing" or "PATH: cannot write".
void write_model_text(const std::string& path, const std::string& text);

}  // namespace linea::io
