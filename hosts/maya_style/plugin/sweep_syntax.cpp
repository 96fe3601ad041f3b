// The lineaSweep syntax, declared like a Maya plug-in's newSyntax().
#include "sweep_syntax.h"

namespace linea_maya {

MSyntax sweep_syntax() {
  MSyntax syntax;
  syntax.addFlag(kTypeFlag, kTypeFlagLong, MSyntax::kString);
  syntax.addFlag(kBehaviourFlag, kBehaviourFlagLong, MSyntax::kString);
  syntax.addFlag(kScaleFlag, kScaleFlagLong, MSyntax::kDouble);
  syntax.addFlag(kScaleStartFlag, kScaleStartFlagLong, MSyntax::kDouble);
  syntax.addFlag(kScaleEndFlag, kScaleEndFlagLong, MSyntax::kDouble);
  syntax.addFlag(kPortionFlag, kPortionFlagLong, MSyntax::kString);
  syntax.makeFlagMultiUse(kPortionFlag);
  syntax.addFlag(kAlphaFlag, kAlphaFlagLong, MSyntax::kDouble);
  syntax.addFlag(kLevelFlag, kLevelFlagLong, MSyntax::kLong);
  syntax.addFlag(kCreaseFlag, kCreaseFlagLong, MSyntax::kDouble);
  syntax.addFlag(kClosedFlag, kClosedFlagLong, MSyntax::kBoolean);
  syntax.addFlag(kNoWidthFlag, kNoWidthFlagLong);
  syntax.addFlag(kNoHeightFlag, kNoHeightFlagLong);
  syntax.addFlag(kPatternFlag, kPatternFlagLong, MSyntax::kString, MSyntax::kLong);
  syntax.addFlag(kStepFlag, kStepFlagLong, MSyntax::kDouble, MSyntax::kDouble, MSyntax::kDouble);
  syntax.addFlag(kAngleFlag, kAngleFlagLong, MSyntax::kAngle);
  syntax.addFlag(kAxisPointFlag, kAxisPointFlagLong, MSyntax::kDouble, MSyntax::kDouble, MSyntax::kDouble);
  syntax.addFlag(kAxisDirectionFlag, kAxisDirectionFlagLong, MSyntax::kDouble, MSyntax::kDouble,
                 MSyntax::kDouble);
  syntax.setObjectType(MSyntax::kSelectionList);
  syntax.useSelectionAsDefault(true);
  return syntax;
}

}  // namespace linea_maya
