#pragma once
// Loads, curves and initial conditions.
#include <utility>
#include <vector>

#include "core/expression.h"
#include "core/source_location.h"
#include "core/vec3.h"

namespace pdamp {

/// *DEFINE_CURVE (points) or *DEFINE_CURVE_FUNCTION (an expression of TIME).
/// value(t) = SFO * (f(t / SFA - OFFA) + OFFO), as LS-DYNA scales after offsetting; a point curve is linear between
/// points and holds its end values outside them.
struct Curve {
  int id = 0;
  double abscissa_scale = 1.0;                    // SFA
  double ordinate_scale = 1.0;                    // SFO
  double abscissa_offset = 0.0;                   // OFFA
  double ordinate_offset = 0.0;                   // OFFO
  std::vector<std::pair<double, double>> points;  // empty for a function curve
  bool is_function = false;
  Expression function;  // variable slot 0 is TIME
  SourceLocation where;

  double value(double t) const;
};

/// *LOAD_NODE_SINE: F = AMPL sin(2 pi FREQ (t - TSTART) + PHASE) for TSTART <= t <= TEND.
struct SineLoad {
  int node = 0;
  int dof = 1;
  double amplitude = 0.0;  // force
  double frequency = 0.0;  // Hz (1/time)
  double phase_deg = 0.0;
  double t_start = 0.0;
  double t_end = 0.0;  // 0: to the end
  SourceLocation where;
};

enum class SweepMode { Stepped = 1, Linear = 2, Logarithmic = 3 };

/// *LOAD_NODE_SWEEP: a phase-continuous sine whose frequency moves from F1 to F2.
struct SweepLoad {
  int node = 0;
  int dof = 1;
  double amplitude = 0.0;
  double f1 = 0.0, f2 = 0.0;  // Hz
  SweepMode mode = SweepMode::Stepped;
  double dwell = 0.0;  // stepped: time per frequency; continuous: total sweep time
  int steps = 0;       // stepped: number of frequencies, F1 and F2 included
  SourceLocation where;

  double duration() const { return mode == SweepMode::Stepped ? dwell * steps : dwell; }
};

/// *LOAD_NODE_POINT: F = SF * curve(t).
struct CurveLoad {
  int node = 0;
  int dof = 1;
  int curve = 0;
  double scale = 1.0;
  SourceLocation where;
};

struct Gravity {
  Vec3 acceleration = Vec3::Zero();
  SourceLocation where;
};

/// *LOAD_BODY_CENTRIFUGAL: the body load of a frame spinning at OMEGA about an axis.
struct CentrifugalField {
  double omega = 0.0;  // rad/time
  Vec3 point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // unit
  bool coriolis = false;
  SourceLocation where;
};

struct InitialVelocity {
  int node = 0;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  SourceLocation where;
};

struct InitialDisplacement {
  int node = 0;
  Vec3 displacement = Vec3::Zero();
  SourceLocation where;
};

}  // namespace pdamp
