#pragma once
// The particles as structure of arrays: one vector per field. Indices change when the particles are
// reordered for locality; node ids never do.
#include <cstddef>
#include <vector>

#include "core/vec3.h"

namespace pdamp {

struct ParticleState {
  std::vector<int> node_id;      ///< the particle-centre node's id
  std::vector<Vec3> x;           ///< position, length
  std::vector<Vec3> v;           ///< velocity, length/time
  std::vector<Vec3> omega;       ///< angular velocity, rad/time
  std::vector<Vec3> force;       ///< force this step, force
  std::vector<Vec3> torque;      ///< torque this step, force*length
  std::vector<Vec3> x_at_build;  ///< position when the neighbour lists were last built
  std::vector<double> radius;    ///< length
  std::vector<double> mass;      ///< mass
  std::vector<double> inv_mass;     ///< 1/mass
  std::vector<double> inv_inertia;  ///< 1/I with I = 2/5 m r^2 (solid sphere)
  std::vector<int> material;     ///< index into the run's material table
  std::vector<int> cavity;       ///< index of the cavity that holds the particle
  std::vector<double> body_potential0;  ///< m times the body-load potential at the start (for pe_body)
  std::vector<Vec3> applied;     ///< node loads and Coriolis at the last step (trapezoidal work)

  size_t size() const { return x.size(); }
  void resize(size_t n);
  /// Applies one permutation to every field: new index k holds old index order[k].
  void reorder(const std::vector<size_t>& order);
};

}  // namespace pdamp
