#include "model/temperature.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/text.h"

namespace pdamp {
namespace {

const char* kMatAdd = "MAT_ADD_TEMPERATURE_CURVES";
const char* kContact = "CONTACT_PARTICLE";

[[noreturn]] void fail(const SourceLocation& where, const std::string& keyword, const std::string& field,
                       const std::string& message) {
  throw InputError(where, keyword, field, message);
}

// One curve field of a temperature card: where it is written and what it gives.
struct CurveField {
  const SourceLocation& where;
  const char* keyword;
  const char* field;     // LCE, LCTAU, LCFRIC ...
  std::string property;  // "E0 of material 3", "FRIC" ...
};

// The curve's value at temperature `t`, with a warning when `t` lies outside its points.
double value_at(Model& m, int curve_id, double t, const CurveField& f) {
  const Curve* c = m.curve(curve_id);
  if (!c)
    fail(f.where, f.keyword, f.field,
         "curve " + std::to_string(curve_id) + " is not defined by *DEFINE_CURVE or *DEFINE_CURVE_FUNCTION");
  const double v = c->value(t);
  if (!std::isfinite(v))
    fail(f.where, f.keyword, f.field,
         "curve " + std::to_string(curve_id) + " is not finite at T = " + format_real(t) + " (" + f.property + ")");
  if (!c->is_function) {
    // The abscissas as temperatures: T = SFA (a + OFFA) (Curve::value inverts this).
    const double a0 = c->abscissa_scale * (c->points.front().first + c->abscissa_offset);
    const double a1 = c->abscissa_scale * (c->points.back().first + c->abscissa_offset);
    const double lo = std::min(a0, a1), hi = std::max(a0, a1);
    if (t < lo || t > hi)
      m.warnings.push_back("*" + std::string(f.keyword) + " " + f.field + " (" + f.property +
                           "): T = " + format_real(t) + " is " + (t < lo ? "below" : "above") +
                           " the temperatures of curve " + std::to_string(curve_id) + " (" + format_real(lo) + " to " +
                           format_real(hi) + "): its end value " + format_significant(v) + " holds");
  }
  return v;
}

const MaterialTemperatureCurves* first_with_curves(const Model& m, const char** field) {
  for (const MaterialTemperatureCurves& t : m.temperature_curves) {
    const std::pair<int, const char*> fields[] = {
        {t.modulus, "LCE"}, {t.long_term_modulus, "LCEINF"}, {t.relaxation_time, "LCTAU"}, {t.poisson_ratio, "LCPR"}};
    for (const auto& [id, name] : fields)
      if (id != 0) {
        *field = name;
        return &t;
      }
  }
  return nullptr;
}

void apply_material_curves(Model& m, const MaterialTemperatureCurves& tc, double t) {
  Material& mat =
      *std::find_if(m.materials.begin(), m.materials.end(), [&](const Material& x) { return x.id == tc.material; });
  const bool maxwell = mat.kind == MaterialKind::ViscoelasticMaxwell3;
  const std::string of = " of material " + std::to_string(mat.id);
  const std::string at = "at T = " + format_real(t) + ", ";
  auto refuse_property = [&](int id, const char* field, const char* property) {
    if (id != 0 && !maxwell)
      fail(tc.where, kMatAdd, field,
           "material " + std::to_string(mat.id) + " is *" + mat.keyword() + ", which has no " + property +
               " (only *MAT_VISCOELASTIC_MAXWELL3 has)");
  };
  refuse_property(tc.long_term_modulus, "LCEINF", "EINF");
  refuse_property(tc.relaxation_time, "LCTAU", "TAU");
  if (tc.modulus != 0 && mat.kind == MaterialKind::Rigid && mat.youngs_modulus == 0.0)
    fail(tc.where, kMatAdd, "LCE",
         "material " + std::to_string(mat.id) +
             " is *MAT_RIGID with E = 0 (a rigid contact); write its contact modulus E > 0 on the card for a curve "
             "of E");

  Material::CardValues card{mat.youngs_modulus, mat.long_term_modulus, mat.relaxation_time, mat.poisson_ratio};
  Material::CardValues now = card;
  const char* e_name = maxwell ? "E0" : "E";
  if (tc.modulus != 0) {
    now.youngs_modulus = value_at(m, tc.modulus, t, {tc.where, kMatAdd, "LCE", e_name + of});
    if (!(now.youngs_modulus > 0.0))
      fail(tc.where, kMatAdd, "LCE",
           at + "curve " + std::to_string(tc.modulus) + " gives " + e_name + " = " +
               format_significant(now.youngs_modulus) + ": the modulus must be > 0");
  }
  if (tc.long_term_modulus != 0) {
    now.long_term_modulus = value_at(m, tc.long_term_modulus, t, {tc.where, kMatAdd, "LCEINF", "EINF" + of});
    if (!(now.long_term_modulus > 0.0))
      fail(tc.where, kMatAdd, "LCEINF",
           at + "curve " + std::to_string(tc.long_term_modulus) +
               " gives EINF = " + format_significant(now.long_term_modulus) + ": the modulus must be > 0");
  }
  if (tc.relaxation_time != 0) {
    now.relaxation_time = value_at(m, tc.relaxation_time, t, {tc.where, kMatAdd, "LCTAU", "TAU" + of});
    if (!(now.relaxation_time > 0.0))
      fail(tc.where, kMatAdd, "LCTAU",
           at + "curve " + std::to_string(tc.relaxation_time) +
               " gives TAU = " + format_significant(now.relaxation_time) + ": the relaxation time must be > 0");
  }
  if (tc.poisson_ratio != 0) {
    now.poisson_ratio = value_at(m, tc.poisson_ratio, t, {tc.where, kMatAdd, "LCPR", "PR" + of});
    // The card's own range: a value the card refuses does not come in through a curve.
    if (!(now.poisson_ratio >= 0.0 && now.poisson_ratio < 0.5))
      fail(tc.where, kMatAdd, "LCPR",
           at + "curve " + std::to_string(tc.poisson_ratio) + " gives PR = " + format_significant(now.poisson_ratio) +
               ": Poisson's ratio must be in [0, 0.5)");
  }
  if (maxwell && now.long_term_modulus > now.youngs_modulus)
    fail(tc.where, kMatAdd, tc.long_term_modulus != 0 ? "LCEINF" : "LCE",
         at + "EINF = " + format_significant(now.long_term_modulus) +
             " exceeds E0 = " + format_significant(now.youngs_modulus) + ": the long-term modulus must not exceed E0");
  mat.card = card;
  mat.at_temperature = true;
  mat.youngs_modulus = now.youngs_modulus;
  mat.long_term_modulus = now.long_term_modulus;
  mat.relaxation_time = now.relaxation_time;
  mat.poisson_ratio = now.poisson_ratio;
}

void apply_friction_curves(Model& m, double t) {
  ContactSettings& c = m.contact;
  c.card_friction = c.friction;
  c.card_wall_friction = c.wall_friction;
  auto friction = [&](int id, const char* field, const char* property) {
    const double v = value_at(m, id, t, {c.curves_where, kContact, field, property});
    if (!(v >= 0.0))
      fail(c.curves_where, kContact, field,
           "at T = " + format_real(t) + ", curve " + std::to_string(id) + " gives " + property + " = " +
               format_significant(v) + ": a friction coefficient must be >= 0");
    return v;
  };
  if (c.friction_curve != 0) {
    c.friction = friction(c.friction_curve, "LCFRIC", "FRIC");
    // FRICW left empty follows FRIC, at temperature too.
    if (c.wall_friction_curve == 0 && !c.wall_friction_given) c.wall_friction = c.friction;
  }
  if (c.wall_friction_curve != 0) c.wall_friction = friction(c.wall_friction_curve, "LCFRICW", "FRICW");
}

}  // namespace

void apply_temperature(Model& m) {
  for (const MaterialTemperatureCurves& tc : m.temperature_curves)
    if (!m.material(tc.material))
      fail(tc.where, kMatAdd, "MID", "material " + std::to_string(tc.material) + " is not defined");
  if (!m.temperature) {
    const std::string need = "temperature curves need the run temperature: the deck has no *CONTROL_TEMPERATURE";
    const char* field = nullptr;
    if (const MaterialTemperatureCurves* tc = first_with_curves(m, &field)) fail(tc->where, kMatAdd, field, need);
    if (m.contact.friction_curve != 0) fail(m.contact.curves_where, kContact, "LCFRIC", need);
    if (m.contact.wall_friction_curve != 0) fail(m.contact.curves_where, kContact, "LCFRICW", need);
    return;
  }
  const double t = m.temperature->value;
  for (const MaterialTemperatureCurves& tc : m.temperature_curves) apply_material_curves(m, tc, t);
  apply_friction_curves(m, t);
  const char* field = nullptr;
  if (!first_with_curves(m, &field) && m.contact.friction_curve == 0 && m.contact.wall_friction_curve == 0)
    m.warnings.push_back("*CONTROL_TEMPERATURE T = " + format_real(t) +
                         ", but no *MAT_ADD_TEMPERATURE_CURVES or *CONTACT_PARTICLE LCFRIC/LCFRICW: nothing depends "
                         "on it");
}

}  // namespace pdamp
