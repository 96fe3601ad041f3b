// MArgList: typed access to command words, and the command-line splitter.
#include "maya/MArgList.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

bool parse_double_word(const std::string& word, double& value) {
  if (word.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(word.c_str(), &end);
  if (end != word.c_str() + word.size() || errno == ERANGE || !std::isfinite(parsed)) return false;
  value = parsed;
  return true;
}

bool parse_int_word(const std::string& word, int& value) {
  if (word.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(word.c_str(), &end, 10);
  if (end != word.c_str() + word.size() || errno == ERANGE ||
      parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max())
    return false;
  value = static_cast<int>(parsed);
  return true;
}

bool parse_bool_word(const std::string& word, bool& value) {
  // The words MEL accepts for a boolean.
  if (word == "true" || word == "on" || word == "yes" || word == "1") {
    value = true;
    return true;
  }
  if (word == "false" || word == "off" || word == "no" || word == "0") {
    value = false;
    return true;
  }
  return false;
}

namespace {
MStatus word_error(unsigned int index, const std::string& word, const char* what) {
  return MStatus(MS::kInvalidParameter,
                 "argument " + std::to_string(index) + ": '" + word + "' is not " + what);
}
MStatus index_error(unsigned int index, unsigned int length) {
  return MStatus(MS::kInvalidParameter, "argument " + std::to_string(index) + ": the list has only " +
                                            std::to_string(length) + " arguments");
}
}  // namespace

MString MArgList::asString(unsigned int index, MStatus* status) const {
  if (index >= length()) {
    if (status) *status = index_error(index, length());
    return {};
  }
  if (status) *status = MS::kSuccess;
  return words_[index];
}

double MArgList::asDouble(unsigned int index, MStatus* status) const {
  double value = 0.0;
  if (index >= length()) {
    if (status) *status = index_error(index, length());
  } else if (!parse_double_word(words_[index], value)) {
    if (status) *status = word_error(index, words_[index], "a number");
  } else if (status) {
    *status = MS::kSuccess;
  }
  return value;
}

int MArgList::asInt(unsigned int index, MStatus* status) const {
  int value = 0;
  if (index >= length()) {
    if (status) *status = index_error(index, length());
  } else if (!parse_int_word(words_[index], value)) {
    if (status) *status = word_error(index, words_[index], "an integer");
  } else if (status) {
    *status = MS::kSuccess;
  }
  return value;
}

bool MArgList::asBool(unsigned int index, MStatus* status) const {
  bool value = false;
  if (index >= length()) {
    if (status) *status = index_error(index, length());
  } else if (!parse_bool_word(words_[index], value)) {
    if (status) *status = word_error(index, words_[index], "on/off, true/false, yes/no or 1/0");
  } else if (status) {
    *status = MS::kSuccess;
  }
  return value;
}

bool split_command_line(const std::string& line, MString& command, MArgList& args) {
  std::vector<MString> words;
  std::string word;
  bool in_word = false, quoted = false;
  for (char c : line) {
    if (quoted) {
      if (c == '"') quoted = false;
      else word += c;
    } else if (c == '"') {
      quoted = in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == ';') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quoted) return false;
  if (in_word) words.push_back(word);
  command = words.empty() ? MString() : words.front();
  args = MArgList(words.empty() ? std::vector<MString>() : std::vector<MString>(words.begin() + 1, words.end()));
  return true;
}
