#include "solver/time_step.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "contact/contact_laws.h"
#include "contact/material_table.h"
#include "core/error.h"
#include "core/sphere.h"
#include "core/text.h"

namespace pdamp {

double rayleigh_time(double radius, double density, double youngs, double poisson) {
  const double shear = youngs / (2.0 * (1.0 + poisson));
  return M_PI * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

namespace {

// A plausible largest impact speed when the deck gives none: the fastest of a fall across the
// cavity under the body loads, the initial velocities and the prescribed motion of the cavities.
double estimate_impact_speed(const Model& m) {
  double speed = 0.0;
  double accel = m.gravity ? m.gravity->acceleration.norm() : 0.0;
  for (const Cavity& c : m.cavities) {
    double size = c.kind == CavityKind::Cylinder ? std::hypot(c.diameter, c.length)
                  : c.kind == CavityKind::Box    ? (c.box_max - c.box_min).norm()
                                                 : 0.0;
    if (c.kind == CavityKind::Shell)
      for (const auto& t : c.triangles) size = std::max(size, (t[0] - c.triangles[0][0]).norm());
    double a = accel;
    if (m.centrifugal) {
      const Vec3 d = c.centre - m.centrifugal->point;
      a += m.centrifugal->omega * m.centrifugal->omega * (d - d.dot(m.centrifugal->axis) * m.centrifugal->axis).norm();
    }
    speed = std::max(speed, std::sqrt(2.0 * a * size));
  }
  for (const InitialVelocity& v : m.initial_velocities) speed = std::max(speed, 2.0 * v.velocity.norm());
  // A structure driven by a harmonic force: its steady velocity amplitude over the load's
  // frequencies, F w / |k - m w^2 + i c w| (F / c at resonance), with its springs along that DOF.
  auto driven_speed = [&](int node, int dof, double amplitude, double f_lo, double f_hi) {
    const double mass = m.node_mass(node);
    if (mass <= 0.0) return 0.0;
    double k = 0.0, c = 0.0;
    for (const SpringElement& s : m.springs)
      if ((s.node1 == node || s.node2 == node) && s.dof == dof) k += s.stiffness, c += s.damping;
    double fastest = 0.0;
    const int samples = 400;
    for (int i = 0; i <= samples; ++i) {
      const double w = 2.0 * M_PI * (f_lo + (f_hi - f_lo) * i / samples);
      const double v = std::abs(amplitude) * w / std::hypot(k - mass * w * w, c * w);
      if (std::isfinite(v)) fastest = std::max(fastest, v);  // an undamped resonance has no steady state
    }
    if (k > 0 && c > 0) {
      const double wn = std::sqrt(k / mass);
      if (wn >= 2.0 * M_PI * f_lo && wn <= 2.0 * M_PI * f_hi) fastest = std::max(fastest, std::abs(amplitude) / c);
    }
    return fastest;
  };
  for (const SineLoad& l : m.sine_loads)
    speed = std::max(speed, 2.0 * driven_speed(l.node, l.dof, l.amplitude, l.frequency, l.frequency));
  for (const SweepLoad& l : m.sweep_loads)
    speed = std::max(speed, 2.0 * driven_speed(l.node, l.dof, l.amplitude, std::min(l.f1, l.f2), std::max(l.f1, l.f2)));
  for (const PrescribedMotion& p : m.prescribed_motions) {
    // Sample the motion's speed over the run.
    const Curve& c = *m.curve(p.curve);
    const int samples = 2000;
    const double span = m.controls.end_time;
    double prev = p.scale * c.value(0.0);
    for (int k = 1; k <= samples; ++k) {
      const double t = span * k / samples;
      const double value = p.scale * c.value(t);
      const double v = p.kind == MotionKind::Displacement ? std::abs(value - prev) / (span / samples)
                       : p.kind == MotionKind::Velocity   ? std::abs(value)
                                                          : std::abs(value) * t;
      speed = std::max(speed, 2.0 * v);
      prev = value;
    }
  }
  return speed;
}

/// The time scales a step must resolve (infinity where there is none).
struct TimeScales {
  double rayleigh = INFINITY;          ///< Rayleigh wave across the smallest sphere of each material
  double contact = INFINITY;           ///< the normal law's shortest impact at the impact speed
  std::string contact_between;         ///< which contact that is, for messages
  double structure = INFINITY;         ///< period of the stiffest spring-mass pair
  double structure_stable = INFINITY;  ///< a step below which the springs cannot go unstable: 2 / omega_max
  std::string structure_node;          ///< the node that sets it, for messages
  double tangential = INFINITY;        ///< the tangential law's own limit (viscous friction, TMODEL 2)
};

TimeScales time_scales(const Model& m, double impact_speed) {
  TimeScales t;
  const ContactLaws laws = select_contact_laws(m);
  const MaterialTable table = build_material_table(m, laws, 1.0);
  for (const ParticleSphere& p : m.particles) {  // generated ones included
    const Material& mat = m.part_material(p.part);
    // A softened contact (SFS) stands for a softer sphere: its Rayleigh time grows alike.
    const double youngs = mat.youngs_modulus * m.contact.stiffness_scale;
    t.rayleigh = std::min(t.rayleigh, rayleigh_time(p.radius, mat.density, youngs, mat.poisson_ratio));
    if (impact_speed <= 0.0) continue;
    const double mass = sphere_mass(mat.density, p.radius);
    const int a = table.index_of(mat.id);
    // Against an equal sphere, and against each wall material.
    const MaterialPair& pp = table.particle_particle[static_cast<size_t>(a * table.count() + a)];
    // The contact's name is written only when it is the shortest so far (a million spheres of one
    // size name it once).
    auto shortest = [&](double time, const Cavity* wall_of) {
      if (!(time < t.contact)) return;
      t.contact = time;
      const std::string size = " of part " + std::to_string(p.part) + " (radius " + format_significant(p.radius) + ")";
      t.contact_between =
          wall_of ? "a sphere" + size + " and the wall of cavity " + std::to_string(wall_of->id) : "two spheres" + size;
    };
    shortest(laws.contact_time(mass / 2, p.radius / 2, pp, impact_speed), nullptr);
    for (const Cavity& cav : m.cavities) {
      const int w = table.index_of(m.part(cav.wall_part)->material);
      const MaterialPair& pw = table.particle_wall[static_cast<size_t>(a * table.count() + w)];
      shortest(laws.contact_time(mass, p.radius, pw, impact_speed), &cav);
    }
  }
  for (const SpringElement& s : m.springs) {
    double mass = m.node_mass(s.node1);
    if (s.node2) mass = std::min(mass, m.node_mass(s.node2));
    if (s.stiffness > 0.0 && mass > 0.0)
      t.structure = std::min(t.structure, 2.0 * M_PI * std::sqrt(mass / s.stiffness));
  }
  // omega_max^2 <= the largest row sum of M^-1 K (Gershgorin): per node, its ground springs' stiffness
  // plus twice that of its springs to other nodes, over its mass. So 2 / omega_max >= the step below.
  std::map<int, double> row_stiffness;
  for (const SpringElement& s : m.springs) {
    if (!(s.stiffness > 0.0)) continue;
    row_stiffness[s.node1] += (s.node2 ? 2.0 : 1.0) * s.stiffness;
    if (s.node2) row_stiffness[s.node2] += 2.0 * s.stiffness;
  }
  for (const auto& [node, stiffness] : row_stiffness) {
    const double mass = m.node_mass(node);
    if (!(mass > 0.0)) continue;
    const double stable = 2.0 / std::sqrt(stiffness / mass);
    if (stable < t.structure_stable) {
      t.structure_stable = stable;
      t.structure_node = "node " + std::to_string(node) + " (springs of stiffness " + format_significant(stiffness) +
                         " on mass " + format_significant(mass) + ")";
    }
  }
  t.tangential = laws.step_limit(m);
  return t;
}

/// TSSFAC times the smallest of the fractions of the time scales; `c.governs` names which.
void automatic_step(const Model& m, const TimeScales& t, TimeStepChoice& c) {
  const double by_rayleigh = kRayleighFraction * t.rayleigh;
  const double by_contact = t.contact / kStepsPerContact;
  const double by_structure = t.structure / 200.0;  // 200 steps per period of the fastest structural mode
  double base = std::min({by_rayleigh, by_contact, by_structure, t.tangential});
  if (!std::isfinite(base)) base = m.controls.end_time / 1000.0;
  c.dt = m.controls.time_step_scale * base;
  if (!(c.dt > 0.0) || !std::isfinite(c.dt))
    throw InputError(SourceLocation{m.deck_path, 1}, "CONTROL_TIMESTEP", "DTINIT",
                     "the automatic time step came out as " + format_significant(c.dt) +
                         "; give DTINIT, or VMAX in *CONTROL_PARTICLE");
  c.governs = base == by_contact     ? "contact time"
              : base == by_rayleigh  ? "Rayleigh time"
              : base == by_structure ? "structure"
              : base == t.tangential ? "viscous friction"
                                     : "end time";
}

/// One line for the log: the step and what set it.
std::string explain(const Model& m, const TimeScales& t, const TimeStepChoice& c) {
  std::ostringstream why;
  if (c.governs == "DTINIT") {
    why << format_significant(c.dt) << ", fixed by DTINIT";
    if (c.dt > t.tangential)
      why << "; warning: above the limit of the viscous friction GAMT (" << format_significant(t.tangential)
          << "), which may then chatter";
    return why.str();
  }
  why << format_significant(c.dt) << " = TSSFAC " << format_significant(m.controls.time_step_scale) << " x ";
  if (c.governs == "contact time")
    why << "contact time " << format_significant(t.contact) << " / " << kStepsPerContact << " at impact speed "
        << format_significant(c.impact_speed)
        << (c.speed_estimated ? " (estimated; set VMAX in *CONTROL_PARTICLE)" : " (VMAX)");
  else if (c.governs == "Rayleigh time")
    why << kRayleighFraction << " x Rayleigh time " << format_significant(t.rayleigh);
  else if (c.governs == "structure")
    why << "structural period " << format_significant(t.structure) << " / 200";
  else if (c.governs == "viscous friction")
    why << "the limit of the viscous friction GAMT, m / (7 GAMT), below which it does not overshoot";
  else
    why << "end time / 1000 (nothing else sets a time scale)";
  if (c.governs != "Rayleigh time" && std::isfinite(t.rayleigh))
    why << "; Rayleigh time " << format_significant(t.rayleigh);
  return why.str();
}

/// How many steps the run takes; too many for a lifetime is refused, days of it warned of.
void add_step_count(const Model& m, TimeStepChoice& c) {
  c.steps = std::ceil(m.controls.end_time / c.dt - 0.5);
  if (m.controls.end_cycle > 0) c.steps = std::min(c.steps, static_cast<double>(m.controls.end_cycle));
  const std::string count = format_significant(c.steps, 3) + " steps of " + format_significant(c.dt) + " (" +
                            c.governs + ") to the end time " + format_significant(m.controls.end_time);
  const std::string size = m.particles.empty()
                               ? std::string()
                               : ", " + format_significant(c.steps * static_cast<double>(m.particles.size()), 3) +
                                     " particle-steps (docs/benchmarks.md: about 1e7 a second on a core)";
  if (c.steps > kMostSteps)
    throw InputError(m.controls.termination_where, "CONTROL_TERMINATION", "ENDTIM",
                     "the run would need " + count + size + ", beyond the " + format_significant(kMostSteps) +
                         " a double's time can count; shorten ENDTIM (or set ENDCYC), or soften what sets the step");
  if (c.steps > kManySteps || c.steps * static_cast<double>(m.particles.size()) > kManyParticleSteps)
    c.warnings.push_back("the run needs " + count + size);
}

}  // namespace

TimeStepChoice choose_time_step(const Model& m) {
  if (m.controls.adaptive_step && m.controls.fixed_time_step > 0.0)
    throw InputError(m.controls.particle_where, "CONTROL_PARTICLE", "DTADAPT",
                     "DTADAPT 1 adapts the automatic step; *CONTROL_TIMESTEP fixes it with DTINIT " +
                         format_significant(m.controls.fixed_time_step) + " (give one or the other)");
  TimeStepChoice c;
  c.impact_speed = m.controls.impact_speed;
  if (c.impact_speed <= 0.0) {
    c.impact_speed = estimate_impact_speed(m);
    c.speed_estimated = true;
  }
  const TimeScales t = time_scales(m, c.impact_speed);
  c.rayleigh_time = std::isfinite(t.rayleigh) ? t.rayleigh : 0.0;
  c.contact_time = std::isfinite(t.contact) ? t.contact : 0.0;
  if (m.controls.fixed_time_step > 0.0) {
    c.dt = m.controls.fixed_time_step;
    c.governs = "DTINIT";
  } else {
    automatic_step(m, t, c);
  }
  c.explanation = explain(m, t, c);
  const double steps_per_contact = t.contact / c.dt;
  if (std::isfinite(t.contact) && steps_per_contact < kFewestStepsPerContact) {
    TimeStepChoice automatic;
    automatic_step(m, t, automatic);
    std::ostringstream w;
    w << "the contact between " << t.contact_between << " lasts " << format_significant(t.contact)
      << " at impact speed " << format_significant(c.impact_speed)
      << (c.speed_estimated ? " (estimated; VMAX in *CONTROL_PARTICLE sets it)" : " (VMAX)") << ", only "
      << format_significant(steps_per_contact, 3) << " steps of " << format_significant(c.dt)
      << (c.governs == "DTINIT" ? " (DTINIT)" : " (TSSFAC x the automatic step)") << "; at least "
      << kFewestStepsPerContact << " steps need a step of " << format_significant(t.contact / kFewestStepsPerContact)
      << " or less (the automatic step at TSSFAC 1: " << format_significant(automatic.dt / m.controls.time_step_scale)
      << ")";
    c.warnings.push_back(w.str());
  }
  add_step_count(m, c);
  if (c.dt >= t.structure_stable)
    c.warnings.push_back("the step " + format_significant(c.dt) + " is at or above the springs' stable step " +
                         format_significant(t.structure_stable) + " (2 / omega_max, bounded at " + t.structure_node +
                         "): the structure's motion may grow without bound; a step below it is safe");
  return c;
}

int StepLadder::rung_for(double v) const {
  size_t k = 0;
  while (k + 1 < speeds.size() && speeds[k] < v) ++k;
  return static_cast<int>(k);
}

int StepLadder::rung_of_step(double dt) const {
  size_t best = 0;
  for (size_t k = 1; k < steps.size(); ++k)
    if (std::abs(steps[k] - dt) < std::abs(steps[best] - dt)) best = k;
  return static_cast<int>(best);
}

StepLadder step_ladder(const Model& m, const TimeStepChoice& initial) {
  StepLadder ladder;
  if (!(initial.impact_speed > 0.0)) return ladder;
  for (int k = 0; k < kLadderRungs; ++k) {
    const double v = initial.impact_speed * kLadderBottom * std::pow(std::sqrt(2.0), k);
    TimeStepChoice c;
    c.impact_speed = v;
    automatic_step(m, time_scales(m, v), c);
    ladder.speeds.push_back(v);
    ladder.steps.push_back(c.dt);
  }
  return ladder;
}

}  // namespace pdamp
