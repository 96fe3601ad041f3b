// MFnNurbsCurve over the stand-in scene's HostCurve.
#include "maya/MFnNurbsCurve.h"

#include "host_shapes.h"
#include "stand_in_maya.h"

MFnNurbsCurve::MFnNurbsCurve(const MDagPath& object, MStatus* ReturnStatus)
    : curve_(StandInMaya::current().curveOf(object)) {
  if (ReturnStatus)
    *ReturnStatus = curve_ ? MStatus(MS::kSuccess)
                           : MStatus(MS::kInvalidParameter, object.partialPathName() + ": not a NURBS curve");
}

int MFnNurbsCurve::numCVs() const { return curve_ ? static_cast<int>(curve_->cvs.size()) : 0; }
int MFnNurbsCurve::degree() const { return curve_ ? curve_->degree : 0; }
MFnNurbsCurve::Form MFnNurbsCurve::form() const {
  return curve_ ? static_cast<Form>(curve_->form) : kInvalid;
}

MStatus MFnNurbsCurve::getCVs(MPointArray& cvs) const {
  if (!curve_) return MS::kFailure;
  cvs = curve_->cvs;
  return MS::kSuccess;
}
