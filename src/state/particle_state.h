#pragma once
// The particles as structure of arrays: one vector per field, listed once in fields(). Indices
// change when the particles are reordered for locality; node ids never do.
#include <cstddef>
#include <vector>

#include "core/field_list.h"
#include "core/vec3.h"

namespace pdamp {

struct ParticleState {
  std::vector<int> node_id;             ///< the particle-centre node's id
  std::vector<Vec3> x;                  ///< position, length
  std::vector<Vec3> v;                  ///< velocity, length/time
  std::vector<Vec3> omega;              ///< angular velocity, rad/time
  std::vector<Vec3> force;              ///< force this step, force
  std::vector<Vec3> torque;             ///< torque this step, force*length
  std::vector<Vec3> x_at_build;         ///< position when the neighbour lists were last built
  std::vector<double> radius;           ///< length
  std::vector<double> mass;             ///< mass
  std::vector<double> inv_mass;         ///< 1/mass
  std::vector<double> inv_inertia;      ///< 1/I with I = 2/5 m r^2 (solid sphere)
  std::vector<int> material;            ///< index into the run's material table
  std::vector<int> cavity;              ///< index of the cavity that holds the particle
  std::vector<double> body_potential0;  ///< m times the body-load potential at the start (for pe_body)
  std::vector<Vec3> applied;            ///< node loads and Coriolis at the last step (trapezoidal work)

  /// Every field, once (core/field_list.h): resize, reorder, the restart file's datasets and their
  /// size checks all use this list.
  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("node_id", s.node_id);
    visit("x", s.x);
    visit("v", s.v);
    visit("omega", s.omega);
    visit("force", s.force);
    visit("torque", s.torque);
    visit("x_at_build", s.x_at_build);
    visit("radius", s.radius);
    visit("mass", s.mass);
    visit("inv_mass", s.inv_mass);
    visit("inv_inertia", s.inv_inertia);
    visit("material", s.material);
    visit("cavity", s.cavity);
    visit("body_potential0", s.body_potential0);
    visit("applied", s.applied);
  }

  size_t size() const { return x.size(); }
  void resize(size_t n) { resize_fields(*this, n); }
  /// Applies one permutation to every field: new index k holds old index order[k].
  void reorder(const std::vector<size_t>& order) { permute_fields(*this, order); }
};

}  // namespace pdamp
