// Views of flat xyz arrays in the shape OpenSubdiv's PrimvarRefiner interpolates.
#pragma once

#include <cstddef>

namespace linea::subdiv {

// One point of a flat array: PrimvarRefiner clears it and adds weighted sources.
struct PointRef {
  double* p;
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const PointRef& src, double weight) {
    p[0] += weight * src.p[0];
    p[1] += weight * src.p[1];
    p[2] += weight * src.p[2];
  }
};

// Indexable wrapper so PrimvarRefiner reads and writes flat arrays in place.
// PrimvarRefiner only reads its source; one mutable type serves both sides.
struct PointArray {
  double* data;
  PointRef operator[](int i) const { return PointRef{data + 3 * static_cast<std::size_t>(i)}; }
};

}  // namespace linea::subdiv
