// The io module's error sentences.
#include "core/io/io_errors.h"

#include <cstring>

#include "core/error.h"

namespace linea::io::detail {

namespace {

std::string describe_errno(int err) {
  // errno is not always set by iostreams; say so rather than print "Success".
  return err != 0 ? std::string(std::strerror(err)) : std::string("unknown I/O error");
}

}  // namespace

void throw_parse_error(const std::string& name, std::size_t line, const std::string& what) {
  throw Error(Status::parse_error, name + ":" + std::to_string(line) + ": " + what);
}

void throw_parse_error(const std::string& name, const std::string& what) {
  throw Error(Status::parse_error, name + ": " + what);
}

void throw_open_error(const std::string& path, bool for_writing, int err) {
  throw Error(Status::io_error, "cannot open '" + path + "' for " +
                                    (for_writing ? "writing" : "reading") + ": " +
                                    describe_errno(err));
}

void throw_read_error(const std::string& name, int err) {
  throw Error(Status::io_error, "cannot read '" + name + "': " + describe_errno(err));
}

void throw_write_error(const std::string& path, int err) {
  throw Error(Status::io_error, "cannot write '" + path + "': " + describe_errno(err));
}

std::string quote(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string shown;
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    shown += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

}  // namespace linea::io::detail
