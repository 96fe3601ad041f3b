// Writes a BSplineSurface as a fixed-format IGES 5.3 file holding one entity 128.
#include "core/bspline/iges_export.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <ctime>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

#include "core/bspline/messages.h"
#include "core/error.h"
#include "core/io/io_errors.h"

namespace linea::bspline {

namespace {

using detail::throw_invalid;

constexpr std::size_t record_width = 80;
constexpr std::size_t text_width = 72;       // S and G data columns
constexpr std::size_t parameter_width = 64;  // P data columns

// An IGES real: the shortest round-trip digits with a decimal point and an
// upper-case exponent ("1.", "-0.25", "1.E-06").
std::string iges_real(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  const std::string text(buffer, result.ptr);
  const std::size_t e = text.find('e');
  std::string mantissa = text.substr(0, e);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  if (e == std::string::npos) return mantissa;
  return mantissa + 'E' + text.substr(e + 1);
}

std::string hollerith(const std::string& text) {
  return std::to_string(text.size()) + "H" + text;
}

std::string right(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

std::string right(long long value, std::size_t width) {
  return right(std::to_string(value), width);
}

std::string left(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

// Packs delimited tokens into lines of at most `width` columns, never
// splitting a token unless it alone is wider (only long strings can be).
std::vector<std::string> wrap(const std::vector<std::string>& tokens, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& token : tokens) {
    if (line.size() + token.size() <= width) {
      line += token;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    std::size_t at = 0;
    while (token.size() - at > width) {
      lines.push_back(token.substr(at, width));
      at += width;
    }
    line = token.substr(at);
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// Parameters joined by ',' and closed by ';' (trailing delimiters attached).
std::vector<std::string> delimit(std::vector<std::string> parameters) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    parameters[i] += i + 1 == parameters.size() ? ';' : ',';
  }
  return parameters;
}

void check_text(const std::string& name, const std::string& text) {
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7e) {
      throw_invalid(name,
                    "IGES text must be printable ASCII; it holds byte " + std::to_string(byte));
    }
  }
}

std::string timestamp_of(const IgesOptions& options) {
  if (!options.timestamp.empty()) {
    const std::string& t = options.timestamp;
    bool ok = t.size() == 15 && t[8] == '.';
    for (std::size_t i = 0; ok && i < t.size(); ++i) {
      ok = i == 8 || (t[i] >= '0' && t[i] <= '9');
    }
    if (!ok) {
      throw_invalid("options.timestamp", "'" + t + "' is not of the form YYYYMMDD.HHNNSS");
    }
    return t;
  }
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y%m%d.%H%M%S", &utc);
  return buffer;
}

std::pair<int, const char*> unit_flag(IgesUnit unit) {
  switch (unit) {
    case IgesUnit::inch:
      return {1, "INCH"};
    case IgesUnit::millimetre:
      return {2, "MM"};
    case IgesUnit::foot:
      return {4, "FT"};
    case IgesUnit::metre:
      return {6, "M"};
    case IgesUnit::centimetre:
      return {10, "CM"};
    case IgesUnit::micron:
      return {9, "UM"};
  }
  return {2, "MM"};
}

// Rows i = 0 and i = count_u - 1 (or the columns along v) coincide, weights too.
bool is_closed(const BSplineSurface& s, bool along_u) {
  const int rows = along_u ? s.count_u() : s.count_v();
  const int length = along_u ? s.count_v() : s.count_u();
  for (int t = 0; t < length; ++t) {
    const int i0 = along_u ? 0 : t;
    const int j0 = along_u ? t : 0;
    const int i1 = along_u ? rows - 1 : t;
    const int j1 = along_u ? t : rows - 1;
    if (s.control_point(i0, j0) != s.control_point(i1, j1)) return false;
    if (s.weight(i0, j0) != s.weight(i1, j1)) return false;
  }
  return true;
}

std::vector<std::string> global_parameters(const BSplineSurface& surface,
                                           const IgesOptions& options) {
  check_text("options.file_name", options.file_name);
  check_text("options.product_id", options.product_id);
  check_text("options.author", options.author);
  check_text("options.organization", options.organization);
  if (options.product_id.empty()) throw_invalid("options.product_id", "must not be empty");
  if (!std::isfinite(options.resolution) || !(options.resolution > 0.0)) {
    throw_invalid("options.resolution",
                  detail::format_number(options.resolution) + " is not a finite number > 0");
  }
  const std::string stamp = hollerith(timestamp_of(options));
  double max_coordinate = 0.0;
  for (const Vec3& p : surface.control_points()) {
    for (double c : p) max_coordinate = std::max(max_coordinate, std::abs(c));
  }
  const auto [flag, unit_name] = unit_flag(options.unit);
  const auto optional_text = [](const std::string& text) {
    return text.empty() ? std::string() : hollerith(text);
  };
  return {
      "1H,",                                // 1 parameter delimiter
      "1H;",                                // 2 record delimiter
      hollerith(options.product_id),        // 3 product id (sender)
      optional_text(options.file_name),     // 4 file name
      hollerith("Linea"),                   // 5 native system id
      hollerith("linea bspline 1"),         // 6 preprocessor version
      "32",                                 // 7 bits of an integer
      "38",                                 // 8 single precision: max power of ten
      "6",                                  // 9 single precision: significant digits
      "308",                                // 10 double precision: max power of ten
      "15",                                 // 11 double precision: significant digits
      hollerith(options.product_id),        // 12 product id (receiver)
      "1.",                                 // 13 model space scale
      std::to_string(flag),                 // 14 units flag
      hollerith(unit_name),                 // 15 units name
      "1",                                  // 16 line weight gradations
      "1.",                                 // 17 width of the maximum line weight
      stamp,                                // 18 date and time of generation
      iges_real(options.resolution),        // 19 minimum user-intended resolution
      iges_real(max_coordinate),            // 20 approximate maximum coordinate
      optional_text(options.author),        // 21 author
      optional_text(options.organization),  // 22 organization
      "11",                                 // 23 version flag: IGES 5.3
      "0",                                  // 24 drafting standard: none
      stamp,                                // 25 date and time the model was made
  };
}

std::vector<std::string> entity_parameters(const BSplineSurface& s) {
  const int nu = s.count_u();
  const int nv = s.count_v();
  bool polynomial = true;
  for (double w : s.weights()) polynomial = polynomial && w == s.weights().front();
  std::vector<std::string> p = {
      "128",
      std::to_string(nu - 1),
      std::to_string(nv - 1),
      std::to_string(s.degree_u()),
      std::to_string(s.degree_v()),
      is_closed(s, true) ? "1" : "0",
      is_closed(s, false) ? "1" : "0",
      polynomial ? "1" : "0",
      "0",
      "0",
  };
  for (double k : s.knots_u().knots()) p.push_back(iges_real(k));
  for (double k : s.knots_v().knots()) p.push_back(iges_real(k));
  // IGES runs the u index fastest; the net is stored with v fastest.
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) p.push_back(iges_real(polynomial ? 1.0 : s.weight(i, j)));
  }
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      for (double c : s.control_point(i, j)) p.push_back(iges_real(c));
    }
  }
  p.push_back(iges_real(s.u_start()));
  p.push_back(iges_real(s.u_end()));
  p.push_back(iges_real(s.v_start()));
  p.push_back(iges_real(s.v_end()));
  return p;
}

void put_record(std::string& out, const std::string& data, char section, std::size_t sequence) {
  out += left(data, text_width);
  out += section;
  out += right(static_cast<long long>(sequence), record_width - text_width - 1);
  out += '\n';
}

}  // namespace

void write_iges(std::ostream& out, const BSplineSurface& surface, const IgesOptions& options) {
  const std::vector<std::string> start = {
      "Linea B-spline surface (IGES entity 128, Rational B-Spline Surface)"};
  const std::vector<std::string> global =
      wrap(delimit(global_parameters(surface, options)), text_width);
  const std::vector<std::string> parameters =
      wrap(delimit(entity_parameters(surface)), parameter_width);

  std::string text;
  for (std::size_t i = 0; i < start.size(); ++i) put_record(text, start[i], 'S', i + 1);
  for (std::size_t i = 0; i < global.size(); ++i) put_record(text, global[i], 'G', i + 1);

  // The entity's two DE records: nine 8-column fields each.
  constexpr long long de_sequence = 1;
  constexpr long long pd_pointer = 1;
  const std::string de1 = right(128, 8) + right(pd_pointer, 8) + right(0, 8) + right(0, 8) +
                          right(0, 8) + right(0, 8) + right(0, 8) + right(0, 8) + "00000000";
  const std::string de2 = right(128, 8) + right(0, 8) + right(0, 8) +
                          right(static_cast<long long>(parameters.size()), 8) + right(0, 8) +
                          std::string(16, ' ') + left("BSPLSURF", 8) + right(0, 8);
  put_record(text, de1, 'D', de_sequence);
  put_record(text, de2, 'D', de_sequence + 1);

  for (std::size_t i = 0; i < parameters.size(); ++i) {
    put_record(text, left(parameters[i], parameter_width) + " " + right(de_sequence, 7), 'P',
               i + 1);
  }
  const std::string counts = "S" + right(static_cast<long long>(start.size()), 7) + "G" +
                             right(static_cast<long long>(global.size()), 7) + "D" + right(2, 7) +
                             "P" + right(static_cast<long long>(parameters.size()), 7);
  put_record(text, counts, 'T', 1);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void write_iges_file(const std::string& path, const BSplineSurface& surface,
                     const IgesOptions& options) {
  // Build first, so bad options do not clobber an existing file.
  std::ostringstream buffer;
  write_iges(buffer, surface, options);
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) io::detail::throw_open_error(path, true, errno);
  const std::string text = buffer.str();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  errno = 0;
  out.flush();
  if (!out) io::detail::throw_write_error(path, errno);
  out.close();
  if (out.fail()) io::detail::throw_write_error(path, errno);
}

}  // namespace linea::bspline
