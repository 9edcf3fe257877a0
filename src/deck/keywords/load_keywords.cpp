#include <cmath>

#include "core/text.h"
#include "deck/keywords/keyword_families.h"

namespace pdamp {
namespace {

FieldSpec positive_id(const std::string& name, const std::string& meaning) {
  return required_int(name, Bounds{0, 2147483647.0, true, false}, meaning);
}
FieldSpec dof_field() { return required_int("DOF", between(1, 3), "degree of freedom: 1 x, 2 y, 3 z"); }

// The header card shared by both curve keywords.
CardSpec curve_header() {
  return CardSpec{{positive_id("LCID", "curve id"),
                   optional_int("SIDR", 0, between(0, 2), "LS-DYNA stress initialisation flag (unused)"),
                   optional_real("SFA", 1.0, "1", Bounds(), "abscissa scale (0 means 1)"),
                   optional_real("SFO", 1.0, "1", Bounds(), "ordinate scale (0 means 1)"),
                   optional_real("OFFA", 0.0, "abscissa", Bounds(), "abscissa offset"),
                   optional_real("OFFO", 0.0, "ordinate", Bounds(), "ordinate offset"),
                   ignored_field("DATTYP", FieldKind::Integer), ignored_field("LCINT", FieldKind::Integer)}};
}

Curve read_curve_header(const ParsedCard& c, ModelBuilder& m) {
  m.claim(IdSpace::Curve, c.integer("LCID"), c, "LCID");
  Curve curve;
  curve.id = c.integer("LCID");
  // LS-DYNA reads a zero scale as 1.
  curve.abscissa_scale = c.real("SFA") == 0.0 ? 1.0 : c.real("SFA");
  curve.ordinate_scale = c.real("SFO") == 0.0 ? 1.0 : c.real("SFO");
  curve.abscissa_offset = c.real("OFFA");
  curve.ordinate_offset = c.real("OFFO");
  curve.where = c.where();
  return curve;
}

}  // namespace

KeywordSpec load_body_gravity_keyword() {
  KeywordSpec k{"LOAD_BODY_GRAVITY", "gravity on every particle and structural node (pdamp)", {}, {}, true, nullptr};
  k.head = {CardSpec{{optional_real("GX", 0.0, "length/time^2", Bounds(), "acceleration x"),
                      optional_real("GY", 0.0, "length/time^2", Bounds(), "acceleration y"),
                      optional_real("GZ", 0.0, "length/time^2", Bounds(), "acceleration z")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    m.model().gravity = Gravity{read_vec3(b.head()[0], "GX", "GY", "GZ"), b.head()[0].where()};
  };
  return k;
}

KeywordSpec load_body_centrifugal_keyword() {
  KeywordSpec k{
      "LOAD_BODY_CENTRIFUGAL", "the body load of a frame spinning about an axis (pdamp)", {}, {}, true, nullptr};
  k.head = {
      CardSpec{{required_real("OMEGA", "rad/time", non_negative(), "spin rate"),
                optional_real("XC", 0.0, "length", Bounds(), "point on the axis, x"),
                optional_real("YC", 0.0, "length", Bounds(), "point on the axis, y"),
                optional_real("ZC", 0.0, "length", Bounds(), "point on the axis, z"),
                optional_real("AX", 0.0, "1", Bounds(), "axis x"), optional_real("AY", 0.0, "1", Bounds(), "axis y"),
                optional_real("AZ", 1.0, "1", Bounds(), "axis z (the axis defaults to z)"),
                optional_int("CORIOLIS", 0, between(0, 1), "1: include the Coriolis force")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    const ParsedCard& c = b.head()[0];
    const Vec3 axis = read_vec3(c, "AX", "AY", "AZ");
    if (axis.norm() == 0.0) c.fail("AX", "the axis (AX, AY, AZ) must not be zero");
    m.model().centrifugal = CentrifugalField{c.real("OMEGA"), read_vec3(c, "XC", "YC", "ZC"), axis.normalized(),
                                             c.integer("CORIOLIS") == 1, c.where()};
  };
  return k;
}

KeywordSpec load_node_sine_keyword() {
  KeywordSpec k{
      "LOAD_NODE_SINE", "a harmonic force AMPL sin(2 pi FREQ (t - TSTART) + PHASE) on a node (pdamp)", {}, {}, false,
      nullptr};
  k.repeat = {CardSpec{{positive_id("NID", "loaded node"), dof_field(),
                        required_real("AMPL", "force", Bounds(), "force amplitude"),
                        required_real("FREQ", "1/time", positive(), "frequency in Hz (cycles per time unit)"),
                        optional_real("PHASE", 0.0, "degree", Bounds(), "phase"),
                        optional_real("TSTART", 0.0, "time", non_negative(), "start time"),
                        optional_real("TEND", 0.0, "time", non_negative(), "end time (0: to the end)")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.model().sine_loads.push_back({c.integer("NID"), c.integer("DOF"), c.real("AMPL"), c.real("FREQ"),
                                      c.real("PHASE"), c.real("TSTART"), c.real("TEND"), c.where()});
    }
  };
  return k;
}

KeywordSpec load_node_sweep_keyword() {
  KeywordSpec k{"LOAD_NODE_SWEEP",
                "a phase-continuous swept sine force: stepped, linear or logarithmic (pdamp)",
                {},
                {},
                false,
                nullptr};
  k.repeat = {CardSpec{
      {positive_id("NID", "loaded node"), dof_field(), required_real("AMPL", "force", Bounds(), "force amplitude"),
       required_real("F1", "1/time", positive(), "first frequency (Hz)"),
       required_real("F2", "1/time", positive(), "last frequency (Hz); F2 < F1 sweeps down"),
       optional_int("MODE", 1, between(1, 3), "1 stepped, 2 linear, 3 logarithmic"),
       required_real("DWELL", "time", positive(), "stepped: time held at each frequency; continuous: total sweep time"),
       optional_int("NSTEP", 0, non_negative(), "stepped: number of frequencies, F1 and F2 included")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.model().sweep_loads.push_back({c.integer("NID"), c.integer("DOF"), c.real("AMPL"), c.real("F1"), c.real("F2"),
                                       static_cast<SweepMode>(c.integer("MODE")), c.real("DWELL"), c.integer("NSTEP"),
                                       c.where()});
    }
  };
  return k;
}

KeywordSpec load_node_point_keyword() {
  KeywordSpec k{"LOAD_NODE_POINT", "a force SF times a curve on a node", {}, {}, false, nullptr};
  k.repeat = {CardSpec{{positive_id("NID", "loaded node"), dof_field(), positive_id("LCID", "curve id"),
                        optional_real("SF", 1.0, "1", Bounds(), "scale on the curve"),
                        ignored_field("CID", FieldKind::Integer), ignored_field("M1", FieldKind::Integer),
                        ignored_field("M2", FieldKind::Integer), ignored_field("M3", FieldKind::Integer)}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.model().curve_loads.push_back({c.integer("NID"), c.integer("DOF"), c.integer("LCID"), c.real("SF"), c.where()});
    }
  };
  return k;
}

KeywordSpec define_curve_keyword() {
  KeywordSpec k{"DEFINE_CURVE", "a curve of points (abscissa, ordinate), linear between them", {}, {}, false, nullptr};
  k.head = {curve_header()};
  k.repeat = {CardSpec{{optional_real("A", 0.0, "abscissa", Bounds(), "abscissa (usually time)"),
                        optional_real("O", 0.0, "ordinate", Bounds(), "ordinate")},
                       {20, 20}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    Curve curve = read_curve_header(b.head()[0], m);
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      if (!curve.points.empty() && c.real("A") <= curve.points.back().first)
        c.fail("A", "abscissas must increase (" + format_real(c.real("A")) + " follows " +
                        format_real(curve.points.back().first) + ")");
      curve.points.emplace_back(c.real("A"), c.real("O"));
    }
    if (curve.points.size() < 2) b.fail("a curve needs at least two points");
    m.model().curves.push_back(std::move(curve));
  };
  return k;
}

KeywordSpec define_curve_function_keyword() {
  KeywordSpec k{"DEFINE_CURVE_FUNCTION", "a curve given as an expression of TIME", {}, {}, false, nullptr};
  CardSpec function{{text_field("FUNCTION", "an expression of TIME in the *PARAMETER_EXPRESSION grammar")}};
  function.text = true;
  k.head = {curve_header(), function};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    Curve curve = read_curve_header(b.head()[0], m);
    curve.is_function = true;
    const ParsedCard& f = b.head()[1];
    const std::vector<ParameterValue>& params = m.model().parameters;
    try {
      curve.function =
          Expression::compile(f.text("FUNCTION"), [&](const std::string& name) -> std::optional<Expression::Binding> {
            if (name == "TIME") return Expression::Binding{true, 0.0, 0};
            for (const ParameterValue& p : params)
              if (p.name == name) return Expression::Binding{false, p.value, 0};
            return std::nullopt;
          });
    } catch (const ExpressionError& e) {
      f.fail("FUNCTION", "malformed expression '" + f.text("FUNCTION") + "': " + e.what());
    }
    const double at_zero = curve.function.evaluate(std::array<double, 1>{0.0}.data());
    if (!std::isfinite(at_zero)) f.fail("FUNCTION", "the expression is not finite at TIME = 0");
    m.model().curves.push_back(std::move(curve));
  };
  return k;
}

KeywordSpec initial_velocity_node_keyword() {
  KeywordSpec k{"INITIAL_VELOCITY_NODE", "the initial velocity and spin of a node", {}, {}, false, nullptr};
  k.repeat = {CardSpec{{positive_id("NID", "node id"), optional_real("VX", 0.0, "length/time", Bounds(), "velocity x"),
                        optional_real("VY", 0.0, "length/time", Bounds(), "velocity y"),
                        optional_real("VZ", 0.0, "length/time", Bounds(), "velocity z"),
                        optional_real("VXR", 0.0, "rad/time", Bounds(), "angular velocity x"),
                        optional_real("VYR", 0.0, "rad/time", Bounds(), "angular velocity y"),
                        optional_real("VZR", 0.0, "rad/time", Bounds(), "angular velocity z"),
                        ignored_field("ICID", FieldKind::Integer)}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::InitialVelocity, c.integer("NID"), c, "NID");
      m.model().initial_velocities.push_back(
          {c.integer("NID"), read_vec3(c, "VX", "VY", "VZ"), read_vec3(c, "VXR", "VYR", "VZR"), c.where()});
    }
  };
  return k;
}

KeywordSpec initial_displacement_node_keyword() {
  KeywordSpec k{"INITIAL_DISPLACEMENT_NODE",
                "the structure starts displaced, at rest: a ring-down release (pdamp)",
                {},
                {},
                false,
                nullptr};
  k.repeat = {
      CardSpec{{positive_id("NID", "structural node"), optional_real("UX", 0.0, "length", Bounds(), "displacement x"),
                optional_real("UY", 0.0, "length", Bounds(), "displacement y"),
                optional_real("UZ", 0.0, "length", Bounds(), "displacement z")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::InitialDisplacement, c.integer("NID"), c, "NID");
      m.model().initial_displacements.push_back({c.integer("NID"), read_vec3(c, "UX", "UY", "UZ"), c.where()});
    }
  };
  return k;
}

}  // namespace pdamp
