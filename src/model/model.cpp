#include "model/model.h"

#include <cmath>

#include "core/sphere.h"

namespace pdamp {
namespace {

template <typename T>
const T* find(const std::vector<T>& items, const std::unordered_map<int, size_t>& index, int id) {
  const auto it = index.find(id);
  return it == index.end() ? nullptr : &items[it->second];
}

template <typename T>
void index_by_id(const std::vector<T>& items, std::unordered_map<int, size_t>& index) {
  index.clear();
  for (size_t i = 0; i < items.size(); ++i) index.emplace(items[i].id, i);
}

}  // namespace

double mean_sphere_volume(double r0, double r1) {
  if (r1 <= r0) return sphere_volume(r0);
  // E[r^3] for r uniform on [r0, r1] is (r1^4 - r0^4) / (4 (r1 - r0)).
  return 4.0 / 3.0 * M_PI * (std::pow(r1, 4) - std::pow(r0, 4)) / (4.0 * (r1 - r0));
}

void Model::build_indices() {
  index_by_id(nodes, node_index_);
  index_by_id(materials, material_index_);
  index_by_id(parts, part_index_);
  index_by_id(cavities, cavity_index_);
  index_by_id(curves, curve_index_);
  node_mass_.clear();
  for (const MassElement& m : masses) node_mass_[m.node] += m.mass;
}

const Node* Model::node(int id) const { return find(nodes, node_index_, id); }
const Material* Model::material(int id) const { return find(materials, material_index_, id); }
const Part* Model::part(int id) const { return find(parts, part_index_, id); }
const Cavity* Model::cavity(int id) const { return find(cavities, cavity_index_, id); }
const Curve* Model::curve(int id) const { return find(curves, curve_index_, id); }
const Material& Model::part_material(int part_id) const { return *material(part(part_id)->material); }

double Model::node_mass(int id) const {
  const auto it = node_mass_.find(id);
  return it == node_mass_.end() ? 0.0 : it->second;
}

bool Model::is_structural(int id) const {
  if (node_mass(id) > 0.0) return true;
  std::array<bool, 3> held{};
  for (const FixedDofs& f : fixed_dofs)
    if (f.node == id)
      for (int d = 0; d < 3; ++d) held[d] = held[d] || f.fixed[d];
  for (const PrescribedMotion& p : prescribed_motions)
    if (p.node == id) held[p.dof - 1] = true;
  return held[0] && held[1] && held[2];
}

int Model::particle_count(int part_id) const {
  int count = 0;
  for (const ParticleSphere& p : particles) count += p.part == part_id;
  return count;
}

double Model::particle_mass(int part_id) const {
  const double rho = part_material(part_id).density;
  double volume = 0.0;
  for (const ParticleSphere& p : particles)
    if (p.part == part_id) volume += sphere_volume(p.radius);
  return rho * volume;
}

double Model::particle_volume_in(int cavity_id) const {
  double volume = 0.0;
  for (const ParticleSphere& p : particles)
    if (p.cavity == cavity_id) volume += sphere_volume(p.radius);
  return volume;
}

}  // namespace pdamp
