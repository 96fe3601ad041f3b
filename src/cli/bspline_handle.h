// RAII owner of a linea_bspline: released exactly once, not copyable.
#pragma once

#include <linea/linea.h>

namespace linea_cli {

class BSplineHandle {
 public:
  BSplineHandle() = default;
  explicit BSplineHandle(linea_bspline s) : s_(s) {}
  BSplineHandle(const BSplineHandle&) = delete;
  BSplineHandle& operator=(const BSplineHandle&) = delete;
  ~BSplineHandle() { linea_bspline_release(s_); }
  linea_bspline get() const { return s_; }
  linea_bspline* out() { return &s_; }

 private:
  linea_bspline s_ = nullptr;
};

}  // namespace linea_cli
