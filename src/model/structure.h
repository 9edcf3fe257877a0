#pragma once
// The structural side of the paper's master-cavity-node model: nodes, lumped masses,
// springs and dashpots, fixed degrees of freedom and prescribed motion.
#include <array>

#include "core/source_location.h"
#include "core/vec3.h"

namespace pdamp {

struct Node {
  int id = 0;
  Vec3 position = Vec3::Zero();  // length
  SourceLocation where;
};

/// *ELEMENT_MASS: a lumped mass on a node; masses on one node add up.
struct MassElement {
  int id = 0;
  int node = 0;
  double mass = 0.0;  // mass
  SourceLocation where;
};

/// *ELEMENT_SPRING_GROUND (node2 = 0) and *ELEMENT_SPRING: a linear spring and dashpot along one DOF.
struct SpringElement {
  int id = 0;
  int node1 = 0;
  int node2 = 0;           // 0: ground
  int dof = 1;             // 1 x, 2 y, 3 z
  double stiffness = 0.0;  // force/length
  double damping = 0.0;    // force*time/length
  SourceLocation where;
};

/// *BOUNDARY_SPC_NODE: fixed degrees of freedom (x y z rx ry rz).
struct FixedDofs {
  int node = 0;
  std::array<bool, 6> fixed{};
  SourceLocation where;
};

enum class MotionKind { Velocity = 0, Acceleration = 1, Displacement = 2 };

/// *BOUNDARY_PRESCRIBED_MOTION_NODE: the node follows SF * curve(t) along DOF between BIRTH and DEATH.
struct PrescribedMotion {
  int node = 0;
  int dof = 1;
  MotionKind kind = MotionKind::Displacement;
  int curve = 0;
  double scale = 1.0;
  double death = 0.0;  // 0: never
  double birth = 0.0;
  SourceLocation where;
};

}  // namespace pdamp
