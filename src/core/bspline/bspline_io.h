// Reading and writing B-spline surfaces in Linea's versioned text format (and, via iges_export.h,
// IGES).
//
// The format, version 1 (also in docs/bspline-format.md). A UTF-8/ASCII text
// file of lines; '#' starts a comment running to the end of the line; blank
// lines and comments may appear anywhere; tokens are separated by spaces or
// tabs; "\n" and "\r\n" endings are both read. The records come in this
// order, one per line:
//
//   linea-bspline 1                  magic word and format version
//   degree P Q                       degrees along u and v, 1..9
//   rational R                       0: polynomial, 1: rational (NURBS)
//   knots_u M  u_0 ... u_{M-1}       M knots along u, all on this line
//   knots_v L  v_0 ... v_{L-1}       L knots along v
//   control NU NV                    NU = M - P - 1, NV = L - Q - 1
//   x y z          (R = 0)           NU * NV control point lines, or
//   x y z w        (R = 1)           with the weight w > 0
//
// Control point lines run over the net with j (the v index) varying
// fastest: (0,0), (0,1), ..., (0,NV-1), (1,0), ... — the row-major order of
// BSplineSurface::control_points(). Knot vectors obey KnotVector's rules
// (clamped, non-decreasing, finite). Numbers are decimal (std::from_chars
// general format, an optional leading '+'); the writer prints the shortest
// text that reads back as the same double, so write -> read is bit-identical.
// Nothing but comments may follow the last control point.
//
// Errors: Status::parse_error "NAME:LINE: ..." for malformed content
// (including knot vectors KnotVector rejects, weights <= 0 and counts that do
// not match), Status::unsupported "NAME:LINE: ..." for another format
// version, Status::io_error for files that cannot be opened, read or written.
#pragma once

#include <iosfwd>
#include <string>

#include "core/bspline/bspline_surface.h"
#include "core/bspline/iges_export.h"

namespace linea::bspline {

// The format's version written by write_bspline and understood by read_bspline.
inline constexpr int bspline_format_version = 1;

// `name` (usually the path) prefixes error messages.
BSplineSurface read_bspline(std::istream& in, const std::string& name);
void write_bspline(std::ostream& out, const BSplineSurface& surface);

BSplineSurface read_bspline_file(const std::string& path);
void write_bspline_file(const std::string& path, const BSplineSurface& surface);

}  // namespace linea::bspline
