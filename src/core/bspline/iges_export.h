// IGES 5.3 export of a BSplineSurface as entity 128 (Rational B-Spline Surface), for CAD systems.
//
// The file is fixed-format ASCII: 80-column records, column 73 the section
// letter, columns 74-80 the record's sequence number within its section:
//   S  Start: one line of free text;
//   G  Global: the 25 global parameters (',' and ';' delimiters, Hollerith
//      strings), version flag 11 = IGES 5.3;
//   D  Directory Entry: two records for the single entity (type 128, form 0,
//      status 00000000, pointer to its parameter data);
//   P  Parameter Data: columns 1-64 free-format data, 66-72 the DE pointer:
//        128, K1, K2, M1, M2, PROP1..PROP5,
//        S(-M1)..S(N1+M1)   the u knots   (K1 + M1 + 2 values)
//        T(-M2)..T(N2+M2)   the v knots   (K2 + M2 + 2 values)
//        W(0,0), W(1,0), ..., W(K1,K2)    weights, the u index fastest
//        X,Y,Z(0,0), X,Y,Z(1,0), ...      control points, same order
//        U(0), U(1), V(0), V(1);          the parameter range
//      with K1 = count_u - 1, M1 = degree_u (likewise K2, M2 for v),
//      PROP1/PROP2 = 1 when the surface is closed in u/v (first and last
//      rows of the net coincide), PROP3 = 1 when all weights are equal
//      (polynomial; weights are then written as 1.), PROP4 = PROP5 = 0
//      (not periodic);
//   T  Terminate: the record counts of S, G, D and P.
// Reals are printed in their shortest round-trip form with a decimal point
// ("1.", "0.5", "1.E-06"), so a reader gets the exact doubles back.
#pragma once

#include <iosfwd>
#include <string>

#include "core/bspline/bspline_surface.h"

namespace linea::bspline {

// Model units, IGES global parameters 14 (flag) and 15 (name).
enum class IgesUnit { inch, millimetre, foot, metre, centimetre, micron };

struct IgesOptions {
  std::string file_name = "surface.igs";     // global parameter 4; empty = default
  std::string product_id = "linea surface";  // parameters 3 and 12; required
  std::string author;                        // parameter 21; empty = default (none)
  std::string organization;                  // parameter 22; empty = default (none)
  // Parameters 18 and 25, "YYYYMMDD.HHNNSS"; empty = the current UTC time.
  // Give it for reproducible files.
  std::string timestamp;
  IgesUnit unit = IgesUnit::millimetre;
  double resolution = 1e-6;  // parameter 19, minimum user-intended resolution (> 0)
};

// Writes the whole IGES file. Throws Error(invalid_argument) "options.NAME:
// ..." for a malformed timestamp, non-printable or non-ASCII text, an empty
// product id, or a
// resolution that is not finite and > 0. Stream failures are left in the
// stream's state.
void write_iges(std::ostream& out, const BSplineSurface& surface, const IgesOptions& options = {});

// The same into a file; Status::io_error if it cannot be written.
void write_iges_file(const std::string& path, const BSplineSurface& surface,
                     const IgesOptions& options = {});

}  // namespace linea::bspline
