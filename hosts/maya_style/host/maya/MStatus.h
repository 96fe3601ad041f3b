// The stand-in of Maya's MStatus: a status code and the sentence explaining a failure.
#pragma once

#include <string>
#include <utility>

namespace MS {
enum MStatusCode { kSuccess = 0, kFailure = 1, kInvalidParameter = 2, kNotFound = 3 };
}

class MStatus {
 public:
  MStatus() = default;
  MStatus(MS::MStatusCode code) : code_(code) {}  // NOLINT: Maya converts codes implicitly
  MStatus(MS::MStatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  MS::MStatusCode statusCode() const { return code_; }
  const std::string& errorString() const { return message_; }
  bool operator==(MS::MStatusCode code) const { return code_ == code; }
  bool operator!=(MS::MStatusCode code) const { return code_ != code; }
  explicit operator bool() const { return code_ == MS::kSuccess; }

 private:
  MS::MStatusCode code_ = MS::kSuccess;
  std::string message_;
};
