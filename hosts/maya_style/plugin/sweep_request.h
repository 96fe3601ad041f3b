// What the lineaSweep flags ask for, read from an MArgDatabase with errors naming the flag.
#pragma once

#include <linea/linea.h>

#include <vector>

#include "maya/MArgDatabase.h"

namespace linea_maya {

struct SweepRequest {
  linea_feature_class featureClass = LINEA_FEATURE_RIB;
  linea_behaviour behaviour = LINEA_BEHAVIOUR_CONSTANT;
  double k = 1.0, k0 = 1.0, k1 = 1.0;
  std::vector<linea_portion> portions;
  double alpha = 1.0;
  int level = -1;
  double crease = 0.0;
  bool scaleWidth = true, scaleHeight = true;
  int closed = -1;  // -1: as the selection is; 0: must be open; 1: must be closed
  bool generatedPattern = false;
  int patternCount = 0;
  linea_pattern_transform transform{};
};

// Reads every flag; on failure the status holds one sentence starting with
// the flag ("-type/-t: 'ribb' is not one of ...") and @p request is untouched.
MStatus read_sweep_request(const MArgDatabase& args, SweepRequest& request);

// Reads one -portion value, "START:constant:K" or "START:monotone:K0:K1".
MStatus read_portion(const MString& text, linea_portion& portion);

}  // namespace linea_maya
