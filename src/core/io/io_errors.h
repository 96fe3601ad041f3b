// Builders for the io module's error sentences: parse errors with a position, and I/O failures.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace linea::io::detail {

// Status::parse_error "NAME:LINE: what".
[[noreturn]] void throw_parse_error(const std::string& name, std::size_t line,
                                    const std::string& what);

// Status::parse_error "NAME: what" (for errors without a line, e.g. binary data).
[[noreturn]] void throw_parse_error(const std::string& name, const std::string& what);

// Status::io_error "cannot open 'PATH' for reading|writing: <strerror(err)>".
[[noreturn]] void throw_open_error(const std::string& path, bool for_writing, int err);

// Status::io_error "cannot read 'NAME': <strerror(err)>".
[[noreturn]] void throw_read_error(const std::string& name, int err);

// Status::io_error "cannot write 'PATH': <strerror(err)>".
[[noreturn]] void throw_write_error(const std::string& path, int err);

// A token as it may appear inside an error sentence: quoted, shortened if
// long, with unprintable bytes (binary garbage) replaced by '?'.
std::string quote(std::string_view token);

}  // namespace linea::io::detail
