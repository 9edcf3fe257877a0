#pragma once
#include <cstdint>

#include "core/source_location.h"
#include "core/vec3.h"

namespace pdamp {

/// *PARTICLE_SPHERE: one sphere on a particle-centre node.
struct ParticleSphere {
  int node = 0;
  int part = 0;
  double radius = 0.0;           // length
  Vec3 position = Vec3::Zero();  // of its node
  int cavity = 0;                // the cavity that holds it (found when the model is built)
  SourceLocation where;
};

/// *PARTICLE_GENERATE: N spheres placed at random in a cavity, reproducible per seed.
struct ParticleGeneration {
  int part = 0;
  int cavity = 0;
  int count = 0;
  double radius = 0.0;      // length
  double radius_max = 0.0;  // length; equal to radius for one size
  std::uint64_t seed = 0;
  int first_node = 0;  // node ids first_node .. first_node + count - 1
  SourceLocation where;
};

}  // namespace pdamp
