// The core's exception type: a status code plus a sentence naming the culprit.
#pragma once

#include <stdexcept>
#include <string>

namespace linea {

// Mirrors linea_status in include/linea/linea.h (same numeric values).
enum class Status : int {
  ok = 0,
  invalid_argument = 1,
  invalid_handle = 2,
  invalid_mesh = 3,
  io_error = 4,
  parse_error = 5,
  unsupported = 6,
  buffer_too_small = 7,
  out_of_range = 8,
  out_of_memory = 9,
  cancelled = 10,
  internal_error = 11,
};

// Thrown by core code; the C ABI firewall turns it into a status and message.
class Error : public std::runtime_error {
 public:
  Error(Status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  Status status() const noexcept { return status_; }

 private:
  Status status_;
};

}  // namespace linea
