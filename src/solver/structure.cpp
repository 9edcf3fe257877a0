#include "solver/structure.h"

#include <algorithm>

namespace pdamp {
namespace {

bool motion_active(const PrescribedMotion& m, double t) { return t >= m.birth && (m.death <= 0.0 || t <= m.death); }

}  // namespace

Structure::Structure(const Model& model, const BodyLoads& body)
    : model_(&model), body_(&body), loads_(model, [&] {
        std::vector<int> ids;
        for (const Node& n : model.nodes)
          if (model.is_structural(n.id)) ids.push_back(n.id);
        return ids;
      }()) {
  for (const Node& n : model.nodes) {
    if (!model.is_structural(n.id)) continue;
    StructuralNode s;
    s.id = n.id;
    s.x0 = n.position;
    s.mass = model.node_mass(n.id);
    nodes.push_back(s);
    ids_.push_back(n.id);
  }
  for (const FixedDofs& f : model.fixed_dofs) {
    const int k = index_of(f.node);
    if (k < 0) continue;
    for (int d = 0; d < 3; ++d)
      if (f.fixed[d]) nodes[static_cast<size_t>(k)].mode[d] = DofMode::Fixed;
  }
  for (const PrescribedMotion& m : model.prescribed_motions) {
    const int k = index_of(m.node);
    if (k < 0) continue;
    nodes[static_cast<size_t>(k)].mode[m.dof - 1] = DofMode::Prescribed;
    nodes[static_cast<size_t>(k)].motion[m.dof - 1] = &m;
  }
  for (const InitialDisplacement& d : model.initial_displacements) {
    const int k = index_of(d.node);
    if (k >= 0) nodes[static_cast<size_t>(k)].u = d.displacement;
  }
  for (const InitialVelocity& v : model.initial_velocities) {
    const int k = index_of(v.node);
    if (k >= 0) nodes[static_cast<size_t>(k)].v = nodes[static_cast<size_t>(k)].v_half = v.velocity;
  }
  for (StructuralNode& s : nodes)
    for (int d = 0; d < 3; ++d)
      if (s.mode[d] == DofMode::Fixed) s.u[d] = s.v[d] = s.v_half[d] = 0.0;
  for (const SpringElement& s : model.springs)
    springs_.push_back({&s, index_of(s.node1), s.node2 ? index_of(s.node2) : -1});
  last_external_.assign(nodes.size(), Vec3::Zero());
  last_constraint_.assign(nodes.size(), Vec3::Zero());
  last_dashpot_.assign(nodes.size(), Vec3::Zero());
  for (const StructuralNode& s : nodes) body_potential0_.push_back(s.mass * body.potential(s.x0 + s.u));
}

int Structure::index_of(int id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  return it == ids_.end() ? -1 : static_cast<int>(it - ids_.begin());
}

double Structure::prescribed_u(const PrescribedMotion& m, double t, double u_now, double v_half, double dt) const {
  const double value = m.scale * model_->curve(m.curve)->value(t);
  switch (m.kind) {
    case MotionKind::Displacement:
      return value;
    case MotionKind::Velocity:
      return u_now + dt * m.scale * model_->curve(m.curve)->value(t - 0.5 * dt);
    case MotionKind::Acceleration:
      return u_now + dt * (v_half + dt * m.scale * model_->curve(m.curve)->value(t - dt));
  }
  return u_now;
}

void Structure::begin_step(double t, double dt) {
  const double t_new = t + dt;
  for (StructuralNode& s : nodes) {
    for (int d = 0; d < 3; ++d) {
      const PrescribedMotion* m = s.motion[d];
      if (s.mode[d] == DofMode::Prescribed && motion_active(*m, t_new)) {
        const double u_new = prescribed_u(*m, t_new, s.u[d], s.v_half[d], dt);
        s.v_half[d] = (u_new - s.u[d]) / dt;
        s.v[d] = s.v_half[d];
        s.u[d] = u_new;
      } else if (s.mode[d] == DofMode::Fixed || s.mass <= 0.0) {
        s.v_half[d] = s.v[d] = 0.0;  // held (a massless prescribed DOF outside its window is held too)
      } else {
        s.v[d] += 0.5 * dt * s.accel[d];
        s.v_half[d] = s.v[d];
        s.u[d] += dt * s.v[d];
      }
    }
  }
}

void Structure::finish_forces(double t, double dt, double work_dt, const std::vector<Vec3>& reaction) {
  // Velocity-dependent forces see a predicted full-step velocity v(n+1/2) + dt/2 a(n), which keeps
  // the dashpot second-order accurate in an explicit step.
  std::vector<Vec3>& predicted = predicted_;
  std::vector<Vec3>& force = spring_force_;
  std::vector<Vec3>& dashpot = dashpot_force_;
  predicted.resize(nodes.size());
  force.assign(nodes.size(), Vec3::Zero());
  dashpot.assign(nodes.size(), Vec3::Zero());
  for (size_t k = 0; k < nodes.size(); ++k) predicted[k] = nodes[k].v_half + 0.5 * dt * nodes[k].accel;
  for (const SpringRef& r : springs_) {
    if (!computes(static_cast<size_t>(r.a)) && (r.b < 0 || !computes(static_cast<size_t>(r.b)))) continue;
    const int d = r.spring->dof - 1;
    const StructuralNode& a = nodes[static_cast<size_t>(r.a)];
    const double stretch = a.u[d] - (r.b >= 0 ? nodes[static_cast<size_t>(r.b)].u[d] : 0.0);
    const double rate =
        predicted[static_cast<size_t>(r.a)][d] - (r.b >= 0 ? predicted[static_cast<size_t>(r.b)][d] : 0.0);
    const double f_spring = -r.spring->stiffness * stretch;
    const double f_dash = -r.spring->damping * rate;
    force[static_cast<size_t>(r.a)][d] += f_spring + f_dash;
    dashpot[static_cast<size_t>(r.a)][d] += f_dash;
    if (r.b >= 0) {
      force[static_cast<size_t>(r.b)][d] -= f_spring + f_dash;
      dashpot[static_cast<size_t>(r.b)][d] -= f_dash;
    }
  }
  for (size_t k = 0; k < nodes.size(); ++k) {
    StructuralNode& s = nodes[k];
    s.reaction = reaction[k];
    if (!computes(k)) continue;  // its rank computes it
    Vec3 body = Vec3::Zero();
    if (s.mass > 0.0) body = s.mass * (body_->acceleration(s.x0 + s.u) + body_->coriolis(predicted[k]));
    const Vec3 applied =
        load_buffer_[k] + (s.mass > 0.0 ? Vec3(s.mass * body_->coriolis(predicted[k])) : Vec3(Vec3::Zero()));
    s.force = force[k] + body + load_buffer_[k] + reaction[k];
    // Prescribed and fixed DOFs take whatever force keeps them on their path: m a - F.
    Vec3 constraint = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      const PrescribedMotion* m = s.motion[d];
      const bool prescribed = s.mode[d] == DofMode::Prescribed && motion_active(*m, t);
      if (prescribed || s.mode[d] == DofMode::Fixed || s.mass <= 0.0) {
        double a = 0.0;
        if (prescribed) {  // the curve's acceleration, also for a massless node (its reported velocity)
          const double u_next = prescribed_u(*m, t + dt, s.u[d], s.v_half[d], dt);
          a = (u_next - s.u[d]) / dt - s.v_half[d];
          a /= dt;
        }
        constraint[d] = s.mass * a - s.force[d];
        s.accel[d] = a;
      } else {
        s.accel[d] = s.force[d] / s.mass;
      }
    }
    s.constraint = constraint;
    // Work of the loads and constraints, dissipation of the dashpots: trapezoidal over the drift,
    // as velocity Verlet integrates them.
    energy_.external += 0.5 * work_dt * (last_external_[k] + applied).dot(s.v_half);
    energy_.external += 0.5 * work_dt * (last_constraint_[k] + constraint).dot(s.v_half);
    energy_.dashpot -= 0.5 * work_dt * (last_dashpot_[k] + dashpot[k]).dot(s.v_half);
    last_external_[k] = applied;
    last_constraint_[k] = constraint;
    last_dashpot_[k] = dashpot[k];
  }
}

void Structure::end_step(double dt) {
  // Free DOFs with mass, and prescribed ones (inside their window the acceleration is the curve's,
  // outside it a DOF with mass is free): the second half kick gives the full-step velocity.
  for (StructuralNode& s : nodes)
    for (int d = 0; d < 3; ++d)
      if (s.mode[d] != DofMode::Fixed && (s.mass > 0.0 || s.mode[d] == DofMode::Prescribed))
        s.v[d] = s.v_half[d] + 0.5 * dt * s.accel[d];
}

double Structure::kinetic_energy() const {
  double e = 0.0;
  for (const StructuralNode& s : nodes) e += 0.5 * s.mass * s.v.squaredNorm();
  return e;
}

double Structure::spring_energy() const {
  double e = 0.0;
  for (const SpringRef& r : springs_) {
    const int d = r.spring->dof - 1;
    const double stretch =
        nodes[static_cast<size_t>(r.a)].u[d] - (r.b >= 0 ? nodes[static_cast<size_t>(r.b)].u[d] : 0.0);
    e += 0.5 * r.spring->stiffness * stretch * stretch;
  }
  return e;
}

double Structure::body_potential() const {
  double e = 0.0;
  for (size_t k = 0; k < nodes.size(); ++k)
    e += nodes[k].mass * body_->potential(nodes[k].x0 + nodes[k].u) - body_potential0_[k];
  return e;
}

}  // namespace pdamp
