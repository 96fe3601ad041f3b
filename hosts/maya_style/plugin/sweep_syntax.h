// The lineaSweep command's flags (short and long names, as MSyntax declares them) and its syntax.
#pragma once

#include "maya/MSyntax.h"

namespace linea_maya {

inline constexpr const char* kTypeFlag = "-t";
inline constexpr const char* kTypeFlagLong = "-type";
inline constexpr const char* kBehaviourFlag = "-b";
inline constexpr const char* kBehaviourFlagLong = "-behaviour";
inline constexpr const char* kScaleFlag = "-k";
inline constexpr const char* kScaleFlagLong = "-scale";
inline constexpr const char* kScaleStartFlag = "-k0";
inline constexpr const char* kScaleStartFlagLong = "-scaleStart";
inline constexpr const char* kScaleEndFlag = "-k1";
inline constexpr const char* kScaleEndFlagLong = "-scaleEnd";
inline constexpr const char* kPortionFlag = "-p";
inline constexpr const char* kPortionFlagLong = "-portion";
inline constexpr const char* kAlphaFlag = "-a";
inline constexpr const char* kAlphaFlagLong = "-alpha";
inline constexpr const char* kLevelFlag = "-l";
inline constexpr const char* kLevelFlagLong = "-level";
inline constexpr const char* kCreaseFlag = "-c";
inline constexpr const char* kCreaseFlagLong = "-crease";
inline constexpr const char* kClosedFlag = "-cl";
inline constexpr const char* kClosedFlagLong = "-closed";
inline constexpr const char* kNoWidthFlag = "-nws";
inline constexpr const char* kNoWidthFlagLong = "-noWidthScaling";
inline constexpr const char* kNoHeightFlag = "-nhs";
inline constexpr const char* kNoHeightFlagLong = "-noHeightScaling";
inline constexpr const char* kPatternFlag = "-pat";
inline constexpr const char* kPatternFlagLong = "-pattern";
inline constexpr const char* kStepFlag = "-st";
inline constexpr const char* kStepFlagLong = "-step";
inline constexpr const char* kAngleFlag = "-ang";
inline constexpr const char* kAngleFlagLong = "-angle";
inline constexpr const char* kAxisPointFlag = "-ap";
inline constexpr const char* kAxisPointFlagLong = "-axisPoint";
inline constexpr const char* kAxisDirectionFlag = "-ad";
inline constexpr const char* kAxisDirectionFlagLong = "-axisDirection";

// Every flag above; the objects are the selection (edges or vertices of one
// mesh, and one NURBS curve), the active selection when none are given.
MSyntax sweep_syntax();

}  // namespace linea_maya
