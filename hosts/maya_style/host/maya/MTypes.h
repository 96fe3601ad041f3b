// The stand-in host's value types, shaped like Maya's MString, MIntArray, MPoint and MPointArray.
#pragma once

#include <string>
#include <vector>

using MString = std::string;
using MIntArray = std::vector<int>;
using MUintArray = std::vector<unsigned int>;
using MDoubleArray = std::vector<double>;
using MStringArray = std::vector<std::string>;
using int2 = int[2];

// A point with Maya's homogeneous w (1 for positions).
struct MPoint {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  MPoint() = default;
  MPoint(double px, double py, double pz, double pw = 1.0) : x(px), y(py), z(pz), w(pw) {}
};
using MPointArray = std::vector<MPoint>;

// Maya's kinds of objects and components the stand-in knows.
namespace MFn {
enum Type { kInvalid, kMesh, kNurbsCurve, kMeshVertComponent, kMeshEdgeComponent };
}
