// Line-by-line access to a text buffer with 1-based line numbers, and whitespace tokenizing.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace linea::io::detail {

// Walks a buffer line by line; handles "\n" and "\r\n" endings.
class LineSplitter {
 public:
  explicit LineSplitter(std::string_view text, std::size_t first_line_number = 1)
      : text_(text), next_line_number_(first_line_number) {}

  // Sets `line` to the next line without its ending; false at the end.
  bool next(std::string_view& line);
  // The number of the line last returned by next().
  std::size_t line_number() const { return next_line_number_ - 1; }
  // Bytes consumed so far, i.e. where the next line starts.
  std::size_t offset() const { return offset_; }

 private:
  std::string_view text_;
  std::size_t offset_ = 0;
  std::size_t next_line_number_;
};

// The line up to (not including) the first `marker`.
std::string_view strip_comment(std::string_view line, char marker);

// Replaces `tokens` with the whitespace-separated tokens of `line`.
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens);

// The whole stream as bytes; throws Status::io_error if reading fails.
std::string read_all(std::istream& in, const std::string& name);

}  // namespace linea::io::detail
