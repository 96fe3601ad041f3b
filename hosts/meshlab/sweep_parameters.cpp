// Declares the filters' rich parameters and reads them into linea_sweep_params and linea_pattern_transform.
#include "sweep_parameters.h"

#include <cmath>

namespace linea_meshlab {
namespace {

const QStringList kClasses{"Rib", "Groove", "Bump", "Cavity"};
const linea_feature_class kClassValues[] = {LINEA_FEATURE_RIB, LINEA_FEATURE_GROOVE, LINEA_FEATURE_BUMP,
                                            LINEA_FEATURE_CAVITY};
const QStringList kBehaviours{"Constant", "Monotone", "Mixed"};
const linea_behaviour kBehaviourValues[] = {LINEA_BEHAVIOUR_CONSTANT, LINEA_BEHAVIOUR_MONOTONE,
                                            LINEA_BEHAVIOUR_MIXED};

// The layer offered by default as the section: the first one that is not the current layer.
MeshModel* default_section_layer(MeshDocument& document) {
  for (MeshModel* layer : document.meshList)
    if (layer != document.mm()) return layer;
  return document.mm();
}

// One portion, "START:constant:K" or "START:monotone:K0:K1".
bool parse_portion(const QString& text, linea_portion* portion) {
  const QStringList fields = text.split(':');
  bool ok_start = false, ok0 = false, ok1 = true;
  if (fields.size() < 3) return false;
  portion->start = fields[0].trimmed().toInt(&ok_start);
  portion->k0 = fields[2].trimmed().toDouble(&ok0);
  portion->k1 = portion->k0;
  const QString law = fields[1].trimmed().toLower();
  if (law == "constant" && fields.size() == 3) {
    portion->law = LINEA_PORTION_CONSTANT;
  } else if (law == "monotone" && fields.size() == 4) {
    portion->law = LINEA_PORTION_MONOTONE;
    portion->k1 = fields[3].trimmed().toDouble(&ok1);
  } else {
    return false;
  }
  return ok_start && ok0 && ok1;
}

}  // namespace

void add_sweep_parameters(MeshDocument& document, RichParameterList* list) {
  list->addParam(RichMesh("Section", default_section_layer(document), &document, "Section layer",
                          "The layer holding the section: a polyline (PLY edge element) or vertices in order, "
                          "drawn anywhere; only its shape counts. Its first and last points span the width."));
  list->addParam(RichEnum("FeatureClass", 0, kClasses, "Feature",
                          "Rib: the section pushed out along the directrix. Groove: pressed in. "
                          "Bump and cavity: the same, vanishing at both ends of an open directrix."));
  list->addParam(RichEnum("Behaviour", 0, kBehaviours, "Scale behaviour",
                          "How the section's scale varies with arc length along the directrix: constant (K), "
                          "monotone from K0 to K1, or mixed (Portions)."));
  list->addParam(RichFloat("K", 1.0f, "K (constant)", "The scale factor of a constant feature (0 or more)."));
  list->addParam(RichFloat("K0", 1.0f, "K0 (monotone start)", "The scale at the directrix's first vertex."));
  list->addParam(RichFloat("K1", 1.0f, "K1 (monotone end)", "The scale at the directrix's last vertex."));
  list->addParam(RichString("Portions", "", "Portions (mixed)",
                            "The portions of a mixed scale, in order along the directrix, separated by ';': "
                            "START:constant:K or START:monotone:K0:K1, START a position on the directrix "
                            "(0 = its first vertex). Example: 0:monotone:0.3:1; 3:monotone:1:0.3"));
  list->addParam(RichFloat("Alpha", 1.0f, "Alpha (pre-scale)", "Scales the whole section before K (more than 0)."));
  list->addParam(RichEnum("SectionKind", 0, QStringList{"Polyline", "Cubic B-spline"}, "Section points are",
                          "The points themselves, or the control polygon of a cubic B-spline."));
  list->addParam(RichBool("ScaleWidth", true, "Scale the width", "The scale factor scales the section's width."));
  list->addParam(RichBool("ScaleHeight", true, "Scale the height", "The scale factor scales the section's height."));
  list->addParam(RichBool("Reverse", false, "Reverse the directrix",
                          "The directrix runs from its end with the lower vertex index; tick to start at the "
                          "other end (mirrors an asymmetric section, swaps K0 and K1's ends)."));
  list->addParam(RichInt("InsertionLevel", 0, "Insertion level",
                         "The level the feature is inserted at: 0, the control mesh (the layer itself); "
                         "K > 0: Catmull-Clark level K of the layer, which then replaces the layer."));
  list->addParam(RichFloat("Crease", 0.0f, "Crease sharpness",
                           "Semi-sharp crease on the feature's boundary edges, 0 to 10 (0 = smooth). "
                           "It shapes the refined layer only: MeshLab layers hold no creases."));
  list->addParam(RichInt("RefineLevels", 0, "Refine levels",
                         "0: only edit the layer. N > 0: also add a layer with Catmull-Clark level N of the "
                         "result (creases applied), made the current layer."));
}

void add_pattern_parameters(RichParameterList* list) {
  list->addParam(RichEnum("PatternKind", 0, QStringList{"Translation", "Rotation"}, "Pattern",
                          "Each copy moved by Step from the one before, or turned by Angle about the axis."));
  list->addParam(RichInt("Count", 2, "Copies", "Number of features, the selected one included (1 or more)."));
  list->addParam(RichPoint3f("Step", vcg::Point3f(1, 0, 0), "Step (translation)",
                             "The move from one copy to the next."));
  list->addParam(RichPoint3f("AxisPoint", vcg::Point3f(0, 0, 0), "Axis point (rotation)", "A point of the axis."));
  list->addParam(RichPoint3f("AxisDirection", vcg::Point3f(0, 0, 1), "Axis direction (rotation)",
                             "The direction of the axis."));
  list->addParam(RichFloat("Angle", 90.0f, "Angle (rotation, degrees)", "The turn from one copy to the next."));
}

bool read_sweep_parameters(const RichParameterList& list, SweepRequest* request, QStringList* problems) {
  linea_sweep_params& p = request->params;
  linea_sweep_params_init(&p);
  const int class_index = list.getEnum("FeatureClass");
  const int behaviour_index = list.getEnum("Behaviour");
  if (class_index < 0 || class_index >= kClasses.size()) {
    *problems << QString("FeatureClass: %1 is not one of 0..%2 (%3)").arg(class_index).arg(kClasses.size() - 1)
                     .arg(kClasses.join(", "));
  } else {
    p.feature_class = kClassValues[class_index];
  }
  if (behaviour_index < 0 || behaviour_index >= kBehaviours.size()) {
    *problems << QString("Behaviour: %1 is not one of 0..%2 (%3)").arg(behaviour_index)
                     .arg(kBehaviours.size() - 1).arg(kBehaviours.join(", "));
  } else {
    p.behaviour = kBehaviourValues[behaviour_index];
  }
  p.k = list.getFloat("K");
  p.k0 = list.getFloat("K0");
  p.k1 = list.getFloat("K1");
  p.alpha = list.getFloat("Alpha");
  p.section_kind = list.getEnum("SectionKind") == 1 ? LINEA_SECTION_CUBIC_BSPLINE : LINEA_SECTION_POLYLINE;
  p.scale_width = list.getBool("ScaleWidth") ? 1 : 0;
  p.scale_height = list.getBool("ScaleHeight") ? 1 : 0;
  p.insertion_level = list.getInt("InsertionLevel");
  p.crease_sharpness = list.getFloat("Crease");
  request->reverse = list.getBool("Reverse");
  request->refine_levels = list.getInt("RefineLevels");
  if (request->refine_levels < 0 || request->refine_levels > 10) {
    *problems << QString("RefineLevels: %1 is outside 0..10").arg(request->refine_levels);
  }
  request->section_layer = list.getMesh("Section");

  request->portions.clear();
  for (const QString& text : list.getString("Portions").split(';', Qt::SkipEmptyParts)) {
    if (text.trimmed().isEmpty()) continue;
    linea_portion portion{};
    if (!parse_portion(text, &portion)) {
      *problems << QString("Portions: '%1' is not START:constant:K or START:monotone:K0:K1").arg(text.trimmed());
      continue;
    }
    request->portions.push_back(portion);
  }
  if (p.behaviour == LINEA_BEHAVIOUR_MIXED) {
    p.portions = request->portions.data();
    p.portion_count = request->portions.size();
  }
  return problems->isEmpty();
}

linea_pattern_transform read_pattern_parameters(const RichParameterList& list, int* count) {
  linea_pattern_transform t;
  linea_pattern_transform_init(&t);
  t.kind = list.getEnum("PatternKind") == 1 ? LINEA_PATTERN_ROTATION : LINEA_PATTERN_TRANSLATION;
  const vcg::Point3f step = list.getPoint3f("Step");
  const vcg::Point3f point = list.getPoint3f("AxisPoint");
  const vcg::Point3f direction = list.getPoint3f("AxisDirection");
  for (int c = 0; c < 3; ++c) {
    t.step[c] = step[c];
    t.axis_point[c] = point[c];
    t.axis_direction[c] = direction[c];
  }
  t.angle = list.getFloat("Angle") * M_PI / 180.0;
  *count = list.getInt("Count");
  return t;
}

QString class_word(linea_feature_class feature_class, bool plural) {
  switch (feature_class) {
    case LINEA_FEATURE_RIB: return plural ? "ribs" : "rib";
    case LINEA_FEATURE_GROOVE: return plural ? "grooves" : "groove";
    case LINEA_FEATURE_BUMP: return plural ? "bumps" : "bump";
    case LINEA_FEATURE_CAVITY: return plural ? "cavities" : "cavity";
    default: return plural ? "features" : "feature";
  }
}

QStringList diagnostic_lines(linea_diagnostics diagnostics) {
  QStringList lines;
  size_t count = 0;
  if (!diagnostics || linea_diagnostics_count(diagnostics, &count) != LINEA_OK) return lines;
  for (size_t i = 0; i < count; ++i) {
    int32_t code = 0;
    const char* parameter = nullptr;
    const char* message = nullptr;
    if (linea_diagnostics_get(diagnostics, i, &code, &parameter, &message) != LINEA_OK) continue;
    lines << QString("%1: %2 [%3]").arg(parameter).arg(message).arg(linea_diagnostic_code_name(code));
  }
  return lines;
}

}  // namespace linea_meshlab
