// Conversion of the C sweep parameters into the core's FeatureParams, with argument checks.
#include "capi/sweep_params.h"

#include <string>

#include "capi/handles.h"

namespace linea::capi {
namespace {

[[noreturn]] void bad_field(const std::string& field, const std::string& what) {
  throw Error(Status::invalid_argument, "params." + field + ": " + what);
}

void require_array(const void* pointer, std::size_t count, const char* field) {
  if (count > (std::size_t{1} << 26)) bad_field(field, std::to_string(count) + " elements is too many");
  if (count > 0 && pointer == nullptr) bad_field(field, "NULL with a non-zero count");
}

}  // namespace

sweep::FeatureParams to_feature_params(const linea_sweep_params* params) {
  require(params, "params");
  if (params->struct_size < sizeof(linea_sweep_params) || params->struct_size > (std::size_t{1} << 16))
    bad_field("struct_size", "set it with linea_sweep_params_init()");
  sweep::FeatureParams out;
  const int32_t feature_class = enum_value(params->feature_class);
  if (feature_class < LINEA_FEATURE_RIB || feature_class > LINEA_FEATURE_POCKET)
    bad_field("feature_class", std::to_string(feature_class) + " is not a linea_feature_class");
  out.feature_class = static_cast<sweep::FeatureClass>(feature_class);
  require_array(params->section_points, params->section_point_count, "section_points");
  for (std::size_t i = 0; i < params->section_point_count; ++i) {
    const double* p = params->section_points + 3 * i;
    out.section.points.push_back({p[0], p[1], p[2]});
  }
  const int32_t section_kind = enum_value(params->section_kind);
  if (section_kind != LINEA_SECTION_POLYLINE && section_kind != LINEA_SECTION_CUBIC_BSPLINE)
    bad_field("section_kind", std::to_string(section_kind) + " is not a linea_section_kind");
  out.section.kind = section_kind == LINEA_SECTION_POLYLINE ? sweep::SectionKind::polyline
                                                            : sweep::SectionKind::cubic_bspline;
  out.section.closed = params->section_closed != 0;
  require_array(params->directrix, params->directrix_count, "directrix");
  out.directrix.vertices.assign(params->directrix, params->directrix + params->directrix_count);
  out.directrix.closed = params->directrix_closed != 0;
  const int32_t behaviour = enum_value(params->behaviour);
  if (behaviour < LINEA_BEHAVIOUR_CONSTANT || behaviour > LINEA_BEHAVIOUR_MIXED)
    bad_field("behaviour", std::to_string(behaviour) + " is not a linea_behaviour");
  out.scaling.behaviour = static_cast<sweep::Behaviour>(behaviour);
  out.scaling.k = params->k;
  out.scaling.k0 = params->k0;
  out.scaling.k1 = params->k1;
  require_array(params->portions, params->portion_count, "portions");
  for (std::size_t i = 0; i < params->portion_count; ++i) {
    const linea_portion& p = params->portions[i];
    const int32_t law = enum_value(p.law);
    if (law != LINEA_PORTION_CONSTANT && law != LINEA_PORTION_MONOTONE)
      bad_field("portions[" + std::to_string(i) + "].law", "not a linea_portion_law");
    out.scaling.portions.push_back({p.start,
                                    law == LINEA_PORTION_CONSTANT ? sweep::PortionLaw::constant
                                                                  : sweep::PortionLaw::monotone,
                                    p.k0, p.k1});
  }
  out.scaling.alpha = params->alpha;
  out.scaling.scale_width = params->scale_width != 0;
  out.scaling.scale_height = params->scale_height != 0;
  require_array(params->directrix_curve, params->directrix_curve_count, "directrix_curve");
  // Boss and pocket are swept along the curve itself; the other classes snap it onto edges.
  std::vector<sweep::Vec3>& curve =
      sweep::sweeps_region(out.feature_class) ? out.directrix.curve : out.directrix.snap_curve;
  for (std::size_t i = 0; i < params->directrix_curve_count; ++i) {
    const double* p = params->directrix_curve + 3 * i;
    curve.push_back({p[0], p[1], p[2]});
  }
  out.directrix.snap_tolerance = params->snap_tolerance;
  out.insertion_level = params->insertion_level;
  out.crease_sharpness = params->crease_sharpness;
  return out;
}

}  // namespace linea::capi
