// Reader and writer of the linea-bspline text format (see bspline_io.h).
#include "core/bspline/bspline_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/io_errors.h"
#include "core/io/number_text.h"
#include "core/io/text_lines.h"

namespace linea::bspline {

namespace {

using io::detail::quote;
using io::detail::throw_parse_error;

// Walks the content lines (comments and blank lines skipped) of one file.
class RecordReader {
 public:
  RecordReader(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  // The tokens of the next content line; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens) {
    std::string_view line;
    while (lines_.next(line)) {
      io::detail::split_tokens(io::detail::strip_comment(line, '#'), tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  }

  // The next content line, which must exist and start with `keyword`;
  // `shape` describes the whole record for the error message.
  void expect(std::vector<std::string_view>& tokens, std::string_view keyword,
              std::string_view shape) {
    if (!next(tokens)) {
      fail_at(std::max<std::size_t>(lines_.line_number(), 1),
              "the file ends where '" + std::string(shape) + "' was expected");
    }
    if (tokens[0] != keyword) {
      fail("expected '" + std::string(shape) + "', found " + quote(tokens[0]));
    }
  }

  void expect_count(const std::vector<std::string_view>& tokens, std::size_t count,
                    std::string_view shape) {
    if (tokens.size() != count) {
      fail("expected '" + std::string(shape) + "' (" + std::to_string(count) + " tokens), found " +
           std::to_string(tokens.size()) + " tokens");
    }
  }

  std::int64_t integer(std::string_view token, std::string_view what) const {
    return io::detail::parse_integer_or_throw(token, name_, line(), what);
  }
  double number(std::string_view token, std::string_view what) const {
    return io::detail::parse_finite(token, name_, line(), what);
  }

  [[noreturn]] void fail(const std::string& what) const { fail_at(line(), what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw_parse_error(name_, line, what);
  }
  std::size_t line() const { return lines_.line_number(); }
  const std::string& name() const { return name_; }

 private:
  io::detail::LineSplitter lines_;
  const std::string& name_;
};

int read_degree(const RecordReader& reader, std::string_view token, const char* what) {
  const std::int64_t degree = reader.integer(token, what);
  if (degree < 1 || degree > max_degree) {
    reader.fail(std::string(what) + " " + std::to_string(degree) + " is not in 1.." +
                std::to_string(max_degree));
  }
  return static_cast<int>(degree);
}

// "knots_u M k_0 ... k_{M-1}" validated as a KnotVector of `degree`.
KnotVector read_knots(RecordReader& reader, std::vector<std::string_view>& tokens,
                      const char* keyword, int degree) {
  const std::string shape = std::string(keyword) + " COUNT KNOT...";
  reader.expect(tokens, keyword, shape);
  if (tokens.size() < 2) reader.fail("expected '" + shape + "', found no knot count");
  const std::int64_t count = reader.integer(tokens[1], std::string(keyword) + " count");
  if (count < 0 || static_cast<std::uint64_t>(count) != tokens.size() - 2) {
    reader.fail(std::string(keyword) + " announces " + std::to_string(count) +
                " knots but the line holds " + std::to_string(tokens.size() - 2));
  }
  std::vector<double> knots;
  knots.reserve(tokens.size() - 2);
  for (std::size_t i = 2; i < tokens.size(); ++i) {
    knots.push_back(
        reader.number(tokens[i], std::string(keyword) + " knot " + std::to_string(i - 2)));
  }
  try {
    return KnotVector(degree, std::move(knots), keyword);
  } catch (const Error& e) {
    reader.fail(e.what());
  }
}

void append_line(std::string& out, std::string_view keyword, const std::vector<double>& values,
                 bool with_count) {
  out += keyword;
  if (with_count) {
    out += ' ';
    io::detail::append_integer(out, static_cast<std::int64_t>(values.size()));
  }
  for (double value : values) {
    out += ' ';
    io::detail::append_double(out, value);
  }
  out += '\n';
}

std::ifstream open_for_reading(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    io::detail::throw_open_error(path, false, EISDIR);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) io::detail::throw_open_error(path, false, errno);
  return in;
}

}  // namespace

BSplineSurface read_bspline(std::istream& in, const std::string& name) {
  const std::string text = io::detail::read_all(in, name);
  RecordReader reader(text, name);
  std::vector<std::string_view> tokens;

  if (!reader.next(tokens)) reader.fail_at(1, "empty file; expected 'linea-bspline 1'");
  if (tokens[0] != "linea-bspline") {
    reader.fail("not a linea-bspline file: expected 'linea-bspline 1', found " + quote(tokens[0]));
  }
  reader.expect_count(tokens, 2, "linea-bspline VERSION");
  const std::int64_t version = reader.integer(tokens[1], "format version");
  if (version != bspline_format_version) {
    throw Error(Status::unsupported, name + ":" + std::to_string(reader.line()) +
                                         ": format version " + std::to_string(version) +
                                         " is not supported (this reader knows version " +
                                         std::to_string(bspline_format_version) + ")");
  }

  reader.expect(tokens, "degree", "degree P Q");
  reader.expect_count(tokens, 3, "degree P Q");
  const int degree_u = read_degree(reader, tokens[1], "degree_u");
  const int degree_v = read_degree(reader, tokens[2], "degree_v");

  reader.expect(tokens, "rational", "rational 0|1");
  reader.expect_count(tokens, 2, "rational 0|1");
  const std::int64_t rational_flag = reader.integer(tokens[1], "rational flag");
  if (rational_flag != 0 && rational_flag != 1) {
    reader.fail("rational flag " + std::to_string(rational_flag) + " is neither 0 nor 1");
  }
  const bool rational = rational_flag == 1;

  KnotVector knots_u = read_knots(reader, tokens, "knots_u", degree_u);
  KnotVector knots_v = read_knots(reader, tokens, "knots_v", degree_v);

  reader.expect(tokens, "control", "control NU NV");
  reader.expect_count(tokens, 3, "control NU NV");
  const std::int64_t nu = reader.integer(tokens[1], "control count NU");
  const std::int64_t nv = reader.integer(tokens[2], "control count NV");
  if (nu != knots_u.control_count() || nv != knots_v.control_count()) {
    reader.fail("control net " + std::to_string(nu) + " x " + std::to_string(nv) +
                " does not match the knots and degrees, which make it " +
                std::to_string(knots_u.control_count()) + " x " +
                std::to_string(knots_v.control_count()));
  }

  const std::size_t count = static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv);
  const std::size_t width = rational ? 4 : 3;
  const char* shape = rational ? "x y z w" : "x y z";
  std::vector<Vec3> points;
  std::vector<double> weights;
  points.reserve(count);
  if (rational) weights.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::string which = "control point " + std::to_string(k) +
                              " (i = " + std::to_string(k / static_cast<std::size_t>(nv)) +
                              ", j = " + std::to_string(k % static_cast<std::size_t>(nv)) + ")";
    if (!reader.next(tokens)) {
      reader.fail_at(std::max<std::size_t>(reader.line(), 1),
                     "the file ends after " + std::to_string(k) + " of " + std::to_string(count) +
                         " control points");
    }
    if (tokens.size() != width) {
      reader.fail(which + ": expected '" + shape + "' (" + std::to_string(width) +
                  " numbers), found " + std::to_string(tokens.size()) + " tokens");
    }
    points.push_back({reader.number(tokens[0], which + " x"),
                      reader.number(tokens[1], which + " y"),
                      reader.number(tokens[2], which + " z")});
    if (rational) {
      const double w = reader.number(tokens[3], which + " weight");
      if (!(w > 0.0)) reader.fail(which + ": weight " + quote(tokens[3]) + " is not > 0");
      weights.push_back(w);
    }
  }
  if (reader.next(tokens)) {
    reader.fail("unexpected " + quote(tokens[0]) + " after the last control point");
  }
  try {
    return BSplineSurface(std::move(knots_u), std::move(knots_v), std::move(points),
                          std::move(weights));
  } catch (const Error& e) {
    throw_parse_error(name, e.what());
  }
}

void write_bspline(std::ostream& out, const BSplineSurface& surface) {
  std::string text;
  text += "linea-bspline ";
  io::detail::append_integer(text, bspline_format_version);
  text += "\ndegree ";
  io::detail::append_integer(text, surface.degree_u());
  text += ' ';
  io::detail::append_integer(text, surface.degree_v());
  text += surface.is_rational() ? "\nrational 1\n" : "\nrational 0\n";
  append_line(text, "knots_u", surface.knots_u().knots(), true);
  append_line(text, "knots_v", surface.knots_v().knots(), true);
  text += "control ";
  io::detail::append_integer(text, surface.count_u());
  text += ' ';
  io::detail::append_integer(text, surface.count_v());
  text += '\n';
  const auto& points = surface.control_points();
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (c > 0) text += ' ';
      io::detail::append_double(text, points[k][c]);
    }
    if (surface.is_rational()) {
      text += ' ';
      io::detail::append_double(text, surface.weights()[k]);
    }
    text += '\n';
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

BSplineSurface read_bspline_file(const std::string& path) {
  std::ifstream in = open_for_reading(path);
  return read_bspline(in, path);
}

void write_bspline_file(const std::string& path, const BSplineSurface& surface) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) io::detail::throw_open_error(path, true, errno);
  write_bspline(out, surface);
  errno = 0;
  out.flush();
  if (!out) io::detail::throw_write_error(path, errno);
  out.close();
  if (out.fail()) io::detail::throw_write_error(path, errno);
}

}  // namespace linea::bspline
