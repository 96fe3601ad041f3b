// Buffered output for the writers: lines are built in a string and written in large chunks.
#pragma once

#include <ostream>
#include <string>

namespace linea::io::detail {

class TextSink {
 public:
  explicit TextSink(std::ostream& out) : out_(out) { buffer_.reserve(kChunk + 256); }
  TextSink(const TextSink&) = delete;
  TextSink& operator=(const TextSink&) = delete;

  // Append to this, then call end_line().
  std::string& text() { return buffer_; }
  void end_line() {
    buffer_ += '\n';
    if (buffer_.size() >= kChunk) flush();
  }
  // Must be called once at the end; stream errors are left in the stream's state.
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kChunk = 1 << 16;
  std::ostream& out_;
  std::string buffer_;
};

}  // namespace linea::io::detail
