// The text of the sweep options: point lists, vertex paths and portions, parsed or refused with a
// reason.
#include "sweep_text.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <stdexcept>

namespace linea_cli {

namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// Splits on @p separator; every piece is trimmed. "a;b;" gives {"a", "b", ""}.
std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> pieces;
  std::string::size_type begin = 0;
  while (true) {
    const auto end = text.find(separator, begin);
    pieces.push_back(trim(text.substr(begin, end == std::string::npos ? end : end - begin)));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return pieces;
}

double to_double(const std::string& word, const std::string& where) {
  if (word.empty()) throw std::invalid_argument(where + " is empty");
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(word.c_str(), &end);
  if (end != word.c_str() + word.size() || errno == ERANGE)
    throw std::invalid_argument(where + ": '" + word + "' is not a number");
  return value;
}

int32_t to_int32(const std::string& word, const std::string& where) {
  if (word.empty()) throw std::invalid_argument(where + " is empty");
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(word.c_str(), &end, 10);
  if (end != word.c_str() + word.size() || errno == ERANGE || value < INT32_MIN ||
      value > INT32_MAX)
    throw std::invalid_argument(where + ": '" + word + "' is not a whole number");
  return static_cast<int32_t>(value);
}

template <typename Parse>
CLI::Validator validator(Parse parse, const std::string& description) {
  return CLI::Validator(
      [parse](std::string& value) -> std::string {
        try {
          parse(value);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return {};
      },
      description);
}

}  // namespace

std::vector<double> parse_points(const std::string& text, std::size_t minimum_points) {
  std::vector<std::string> pieces = split(text, ';');
  if (pieces.size() > 1 && pieces.back().empty()) pieces.pop_back();
  std::vector<double> coordinates;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::string where = "point " + std::to_string(i + 1);
    const std::vector<std::string> words = split(pieces[i], ',');
    if (words.size() != 3)
      throw std::invalid_argument(where + " ('" + pieces[i] + "') has " +
                                  std::to_string(words.size()) +
                                  " coordinates; write each point as x,y,z and separate points "
                                  "with ';'");
    for (std::size_t k = 0; k < 3; ++k)
      coordinates.push_back(to_double(words[k], where + ", coordinate " + "xyz"[k]));
  }
  if (coordinates.size() / 3 < minimum_points)
    throw std::invalid_argument("expected at least " + std::to_string(minimum_points) +
                                " points 'x,y,z;x,y,z;...', got " +
                                std::to_string(coordinates.size() / 3));
  return coordinates;
}

std::vector<int32_t> parse_indices(const std::string& text) {
  std::vector<std::string> words = split(text, ',');
  if (words.size() > 1 && words.back().empty()) words.pop_back();
  std::vector<int32_t> indices;
  for (std::size_t i = 0; i < words.size(); ++i)
    indices.push_back(to_int32(words[i], "vertex " + std::to_string(i + 1)));
  return indices;
}

linea_portion parse_portion(const std::string& text) {
  const std::vector<std::string> words = split(text, ':');
  const std::string usage = "write START:constant:K or START:monotone:K0:K1, not '" + text + "'";
  if (words.size() < 3) throw std::invalid_argument(usage);
  linea_portion portion{};
  portion.start = to_int32(words[0], "the start position");
  if (words[1] == "constant" && words.size() == 3) {
    portion.law = LINEA_PORTION_CONSTANT;
    portion.k0 = portion.k1 = to_double(words[2], "the factor K");
  } else if (words[1] == "monotone" && words.size() == 4) {
    portion.law = LINEA_PORTION_MONOTONE;
    portion.k0 = to_double(words[2], "the factor K0");
    portion.k1 = to_double(words[3], "the factor K1");
  } else {
    throw std::invalid_argument(usage);
  }
  return portion;
}

CLI::Validator points_text(std::size_t minimum_points) {
  return validator([minimum_points](const std::string& v) { parse_points(v, minimum_points); },
                   "X,Y,Z;X,Y,Z;...");
}

CLI::Validator indices_text() {
  return validator([](const std::string& v) { parse_indices(v); }, "I,J,K,...");
}

CLI::Validator portion_text() {
  return validator([](const std::string& v) { parse_portion(v); },
                   "START:constant:K|START:monotone:K0:K1");
}

}  // namespace linea_cli
