// The stand-in of Maya's MFnNurbsCurve: reads a scene curve's CVs, degree and form.
#pragma once

#include "maya/MObject.h"
#include "maya/MStatus.h"

struct HostCurve;

class MFnNurbsCurve {
 public:
  enum Form { kInvalid = 0, kOpen = 1, kClosed = 2, kPeriodic = 3 };
  explicit MFnNurbsCurve(const MDagPath& object, MStatus* ReturnStatus = nullptr);
  int numCVs() const;
  int degree() const;
  Form form() const;
  MStatus getCVs(MPointArray& cvs) const;

 private:
  const HostCurve* curve_ = nullptr;
};
