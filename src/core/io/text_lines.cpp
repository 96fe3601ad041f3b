// Line splitting, tokenizing and whole-stream reading for the text formats.
#include "core/io/text_lines.h"

#include <cerrno>
#include <istream>

#include "core/io/io_errors.h"

namespace linea::io::detail {

bool LineSplitter::next(std::string_view& line) {
  if (offset_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', offset_);
  std::size_t next_offset = end == std::string_view::npos ? text_.size() : end + 1;
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(offset_, end - offset_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  offset_ = next_offset;
  ++next_line_number_;
  return true;
}

std::string_view strip_comment(std::string_view line, char marker) {
  const std::size_t at = line.find(marker);
  return at == std::string_view::npos ? line : line.substr(0, at);
}

void split_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

std::string read_all(std::istream& in, const std::string& name) {
  std::string text;
  char chunk[1 << 16];
  errno = 0;
  // istream::read turns a failing read(2) into badbit, which `<< rdbuf()` would hide.
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw_read_error(name, errno);
  return text;
}

}  // namespace linea::io::detail
