// The defining parameters of a sweep-like feature (SPEC 2.1-2.4) as plain structs.
#pragma once

#include <cstdint>
#include <vector>

#include "core/curves/vec3_ops.h"

namespace linea::sweep {

using curves::Vec3;

// SPEC 2.1. Extrusions push along the surface normal, intrusions against it.
enum class FeatureClass { rib, groove, bump, cavity, boss, pocket };

enum class SectionKind {
  polyline,       // the points are the section itself (a degree-1 B-spline)
  cubic_bspline,  // the points are the control polygon of a cubic B-spline
};

// How the scale factor sf varies with arc length along the directrix (SPEC 2.2).
enum class Behaviour { constant, monotone, mixed };

// The law of one portion of a mixed behaviour.
enum class PortionLaw { constant, monotone };

struct SectionParams {
  // S0..Sm-1, placed anywhere in space; only their shape matters (the
  // construction moves the section onto each directrix vertex).
  std::vector<Vec3> points;
  SectionKind kind = SectionKind::polyline;
  // A closed loop (boss/pocket). Repeating S0 as the last point also closes it.
  bool closed = false;
};

struct DirectrixParams {
  // Rib, groove, bump, cavity: a path of control-mesh vertex indices whose
  // consecutive vertices share an edge. d(0) is vertices.front(), which
  // orients asymmetric features.
  std::vector<int32_t> vertices;
  // A closed path (the last vertex joins the first). Repeating the first
  // vertex at the end means the same; both are accepted.
  bool closed = false;
  // Boss, pocket: the open curve in space the region inside the (closed)
  // section is swept along, as a polyline starting at the section. Ignored by
  // the other classes (the vertex path above is ignored by boss/pocket).
  std::vector<Vec3> curve;
  // Rib, groove, bump, cavity given by a curve near the surface instead of
  // a vertex path (vertices left empty): snapped onto the path of mesh edges
  // that stays within `snap_tolerance` of it (SPEC 2.7).
  std::vector<Vec3> snap_curve;
  double snap_tolerance = 0.0;
};

// A piece of a mixed behaviour: from its start to the next portion's start
// (the last one runs to d's last vertex, or round to d(0) when d is closed).
struct Portion {
  // Position on the directrix path: 0 is its first vertex, so the first
  // portion starts at 0 (an index into the path, not a mesh vertex index).
  int32_t start = 0;
  PortionLaw law = PortionLaw::constant;
  double k0 = 1.0;  // the value at the portion's start (a constant portion's k)
  double k1 = 1.0;  // the value at its end (monotone only; ignored when constant)
};

struct ScalingParams {
  Behaviour behaviour = Behaviour::constant;
  double k = 1.0;                 // constant: sf = k
  double k0 = 1.0;                // monotone: sf(0) ...
  double k1 = 1.0;                // ... and sf(1), linear in arc length between
  std::vector<Portion> portions;  // mixed, ordered along d
  // Pre-scale applied to the section before sf, so that stored profiles can
  // be reused (SPEC 2.2); sf's factors are relative to alpha * section.
  double alpha = 1.0;
  // Which dimensions sf scales: width (along X') and height (along Y').
  // alpha always scales both. Uniform scaling is the default.
  bool scale_width = true;
  bool scale_height = true;
};

struct FeatureParams {
  FeatureClass feature_class = FeatureClass::rib;
  SectionParams section;
  DirectrixParams directrix;
  ScalingParams scaling;
  // The level the feature is inserted at (SPEC 2.4): 0 or -1 (the default)
  // the control mesh; k >= 1 level k of the refined surface, which then
  // becomes the control mesh (see insert_feature). Directrix vertex indices
  // are indices of that level's mesh.
  int32_t insertion_level = -1;
  // Semi-sharp crease on the feature boundary (SPEC 2.7); 0 = smooth attachment.
  double crease_sharpness = 0.0;
};

// Groove, cavity and pocket go into the surface (the directrix normals are negated).
inline bool is_intrusion(FeatureClass c) {
  return c == FeatureClass::groove || c == FeatureClass::cavity || c == FeatureClass::pocket;
}
// Bump and cavity vanish at both ends: sf(0) = sf(1) = 0.
inline bool vanishes_at_ends(FeatureClass c) {
  return c == FeatureClass::bump || c == FeatureClass::cavity;
}
// Boss and pocket sweep the region inside a closed section along a curve in space.
inline bool sweeps_region(FeatureClass c) {
  return c == FeatureClass::boss || c == FeatureClass::pocket;
}

inline const char* class_name(FeatureClass c) {
  switch (c) {
    case FeatureClass::rib:
      return "rib";
    case FeatureClass::groove:
      return "groove";
    case FeatureClass::bump:
      return "bump";
    case FeatureClass::cavity:
      return "cavity";
    case FeatureClass::boss:
      return "boss";
    case FeatureClass::pocket:
      return "pocket";
  }
  return "feature";
}

inline const char* behaviour_name(Behaviour b) {
  switch (b) {
    case Behaviour::constant:
      return "constant";
    case Behaviour::monotone:
      return "monotone";
    case Behaviour::mixed:
      return "mixed";
  }
  return "unknown";
}

// A rib, groove, bump or cavity whose directrix is a curve to snap onto edges.
inline bool snaps_a_curve(const FeatureParams& params) {
  return !sweeps_region(params.feature_class) && params.directrix.vertices.empty() &&
         !params.directrix.snap_curve.empty();
}

}  // namespace linea::sweep
