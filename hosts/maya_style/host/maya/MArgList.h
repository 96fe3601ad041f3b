// The stand-in of Maya's MArgList: the words of a command line after the command's name.
#pragma once

#include "maya/MStatus.h"
#include "maya/MTypes.h"

class MArgList {
 public:
  MArgList() = default;
  explicit MArgList(std::vector<MString> words) : words_(std::move(words)) {}

  unsigned int length() const { return static_cast<unsigned int>(words_.size()); }
  MString asString(unsigned int index, MStatus* status = nullptr) const;
  double asDouble(unsigned int index, MStatus* status = nullptr) const;
  int asInt(unsigned int index, MStatus* status = nullptr) const;
  bool asBool(unsigned int index, MStatus* status = nullptr) const;
  MArgList& addArg(const MString& word) {
    words_.push_back(word);
    return *this;
  }

 private:
  std::vector<MString> words_;
};

// Splits a MEL-like command line ("lineaSweep -type rib;") into the command's
// name and its arguments; double quotes group words. False on an unclosed quote.
bool split_command_line(const std::string& line, MString& command, MArgList& args);

// The word parsers MArgList and MArgDatabase share: the whole word must be the value.
bool parse_double_word(const std::string& word, double& value);
bool parse_int_word(const std::string& word, int& value);
bool parse_bool_word(const std::string& word, bool& value);
