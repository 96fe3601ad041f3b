// The two parts of a core error's message "parameter: sentence": the parameter it names and the sentence.
#pragma once

#include <string>

namespace linea {

// Core messages name their parameter before the first ": "; a message
// without one names none, and `fallback` stands for it.
inline std::string message_parameter(const std::string& message, const std::string& fallback = "") {
  const std::size_t colon = message.find(": ");
  return colon == std::string::npos ? fallback : message.substr(0, colon);
}

// What follows the parameter: the whole message when it names none.
inline std::string message_sentence(const std::string& message) {
  const std::size_t colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

}  // namespace linea
