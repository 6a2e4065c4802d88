#include "core/line_system.h"

#include <algorithm>
#include <cmath>

namespace shelter {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool held(ElementRole r) {
  return r != ElementRole::Free;
}

/// Removes the normal part of a spring vector while keeping its length (incremental springs
/// turn with the contact plane, Cundall & Strack 1979).
void keep_tangent(Eigen::Vector3d& s, const Eigen::Vector3d& n) {
  const double before = s.norm();
  s -= s.dot(n) * n;
  if (const double after = s.norm(); after > 0) s *= before / after;
}

}  // namespace

LineSystem::LineSystem(const LineProperties& p) : props_(p) {
  const double r = p.radius;
  mass_ = p.density * 4.0 / 3.0 * kPi * r * r * r;
  inertia_ = 0.4 * mass_ * r * r;
}

std::uint32_t LineSystem::add_element(const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) {
  x.push_back(pos);
  v.push_back(vel);
  w.push_back(Eigen::Vector3d::Zero());
  role.push_back(ElementRole::Free);
  line_of.push_back(-1);
  fluid_velocity.push_back(Eigen::Vector3d::Zero());
  wet.push_back(0.0);
  force_.push_back(Eigen::Vector3d::Zero());
  moment_.push_back(Eigen::Vector3d::Zero());
  ground_shear_.push_back(Eigen::Vector3d::Zero());
  hull_shear_.push_back(Eigen::Vector3d::Zero());
  sweep_.push_back(static_cast<std::uint32_t>(x.size() - 1));
  return static_cast<std::uint32_t>(x.size() - 1);
}

int LineSystem::add_line(const std::vector<Eigen::Vector3d>& centres, double length,
                         ElementRole first, ElementRole last) {
  const int line = lines();
  const std::size_t n = centres.size();
  const auto start = static_cast<std::uint32_t>(x.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t e = add_element(centres[k], Eigen::Vector3d::Zero());
    line_of[e] = line;
  }
  role[start] = first;
  if (n > 1) role[start + n - 1] = last;
  line_first_.push_back(start);
  line_last_.push_back(static_cast<std::uint32_t>(start + n - 1));
  bond_first_.push_back(static_cast<std::uint32_t>(bonds.size()));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    LineBond b;
    b.i = static_cast<std::uint32_t>(start + k);
    b.j = b.i + 1;
    b.rest_length = length / static_cast<double>(n - 1);
    b.stiffness = props_.line_stiffness * static_cast<double>(n - 1);  // n - 1 springs in series
    b.pinned = (k == 0 && held(first)) || (k + 2 == n && held(last));
    // The bond's constants, once: they depend on its stiffness and its ends' roles only.
    const double nu = props_.poisson_ratio, zeta = props_.damping_ratio, r = props_.radius;
    b.damping = 2.0 * zeta * std::sqrt(reduced_mass(b.i, b.j) * b.stiffness);
    b.shear_stiffness = b.stiffness / (2.0 * (1.0 + nu));
    b.shear_damping = b.damping / std::sqrt(2.0 * (1.0 + nu));
    b.bend_stiffness = b.stiffness * r * r / 4.0;
    b.twist_stiffness = b.shear_stiffness * r * r / 2.0;
    b.rotation_damping = 2.0 * zeta * std::sqrt(0.5 * inertia_ * b.bend_stiffness);
    bonds.push_back(b);
  }
  bond_last_.push_back(static_cast<std::uint32_t>(bonds.size()));
  return line;
}

void LineSystem::set_fluid(double density, double drag_coefficient) {
  props_.fluid_density = density;
  props_.drag_coefficient = drag_coefficient;
}

void LineSystem::attach(const HullFrame& hull, const std::vector<Eigen::Vector3d>& fairleads) {
  for (int l = 0; l < lines(); ++l) {
    const std::uint32_t e = line_last_[l];
    if (role[e] != ElementRole::Fairlead) continue;
    x[e] = hull.origin + hull.rotation * fairleads[l];
    v[e] = hull.point_velocity(x[e]);
    w[e] = hull.omega;
  }
}

double LineSystem::reduced_mass(std::uint32_t a, std::uint32_t b) const {
  return held(role[a]) || held(role[b]) ? mass_ : 0.5 * mass_;  // a held element has no give
}

void LineSystem::bond_forces(double dt) {
  for (LineBond& b : bonds) {
    b.tension = 0;
    if (b.broken) continue;
    const Eigen::Vector3d d = x[b.j] - x[b.i];
    const double l = d.norm();
    if (!(l > 1e-12 * b.rest_length)) {
      if (failure_.empty())
        failure_ =
            "mooring bond " + std::to_string(&b - bonds.data()) + " collapsed to zero length";
      continue;
    }
    const Eigen::Vector3d n = d / l;
    const double s = l - b.rest_length;
    b.strain = s / b.rest_length;
    if (props_.breaking_strain && b.strain > *props_.breaking_strain) {  // the collapsing condition
      b.broken = true;
      b.strain = 0;
      continue;
    }
    const double cn = b.damping;
    const Eigen::Vector3d vrel = v[b.j] - v[b.i];
    const double fa =
        s > 0 ? std::max(0.0, b.stiffness * s + cn * vrel.dot(n)) : 0.0;  // tension only
    b.tension = fa;
    force_[b.i] += fa * n;
    force_[b.j] -= fa * n;
    if (b.pinned) continue;
    const double ks = b.shear_stiffness, cs = b.shear_damping;  // seed Eqs. 18 and 20
    const Eigen::Vector3d arm = 0.5 * l * n;
    Eigen::Vector3d vt = (v[b.j] - w[b.j].cross(arm)) - (v[b.i] + w[b.i].cross(arm));
    vt -= vt.dot(n) * n;
    keep_tangent(b.shear, n);
    b.shear += dt * vt;
    const Eigen::Vector3d fs = ks * b.shear + cs * vt;  // on i; -fs on j
    force_[b.i] += fs;
    force_[b.j] -= fs;
    const Eigen::Vector3d ts = arm.cross(fs);
    moment_[b.i] += ts;
    moment_[b.j] += ts;
    const double k_bend = b.bend_stiffness, k_twist = b.twist_stiffness, cr = b.rotation_damping;
    const Eigen::Vector3d wrel = w[b.j] - w[b.i];
    double twist = b.rotation.dot(n);
    Eigen::Vector3d bend = b.rotation - twist * n;
    keep_tangent(bend, n);
    twist += dt * wrel.dot(n);
    bend += dt * (wrel - wrel.dot(n) * n);
    b.rotation = bend + twist * n;
    const Eigen::Vector3d m = k_bend * bend + k_twist * twist * n + cr * wrel;  // on i; -m on j
    moment_[b.i] += m;
    moment_[b.j] -= m;
  }
}

void LineSystem::pair_contact(std::uint32_t a, std::uint32_t b, double dt) {
  const double r = props_.radius;
  const Eigen::Vector3d d = x[a] - x[b];
  const double dist2 = d.squaredNorm();
  if (dist2 <= 0) return;  // contact_forces passes only pairs closer than 2 r
  const double dist = std::sqrt(dist2);
  const Eigen::Vector3d n = d / dist;  // from b to a
  const ContactLaw law = sphere_sphere_law(r, props_.young_modulus, props_.poisson_ratio,
                                           props_.damping_ratio, props_.friction);
  const Eigen::Vector3d vrel = (v[a] - w[a].cross(r * n)) - (v[b] + w[b].cross(r * n));
  const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  PairHistory& h = pair_shear_[key];
  h.stamp = stamp_;
  Eigen::Vector3d shear = a < b ? h.shear : Eigen::Vector3d(-h.shear);
  double fn = 0;
  const Eigen::Vector3d f =
      contact_force(law, 2.0 * r - dist, n, vrel, reduced_mass(a, b), shear, dt, fn);
  h.shear = a < b ? shear : Eigen::Vector3d(-shear);
  force_[a] += f;
  force_[b] -= f;
  const Eigen::Vector3d t = (-r * n).cross(f);
  moment_[a] += t;
  moment_[b] += t;
}

void LineSystem::contact_forces(double dt, const HullFrame& hull, LineLoads& loads) {
  const double r = props_.radius;
  // Element against element: sweep and prune along x (the order changes little between sub-steps).
  std::sort(sweep_.begin(), sweep_.end(),
            [&](std::uint32_t a, std::uint32_t b) { return x[a].x() < x[b].x(); });
  ++stamp_;
  for (std::size_t s = 0; s < sweep_.size(); ++s) {
    const std::uint32_t a = sweep_[s];
    for (std::size_t t = s + 1; t < sweep_.size(); ++t) {
      const std::uint32_t b = sweep_[t];
      if (x[b].x() - x[a].x() >= 2.0 * r) break;
      // Lines across the sweep's axis put many elements at one x: reject those apart in y or z
      // here, before the pair's work.
      if ((x[a] - x[b]).squaredNorm() >= 4.0 * r * r) continue;
      if (held(role[a]) && held(role[b])) continue;
      if (line_of[a] >= 0 && line_of[a] == line_of[b] && (a + 1 == b || b + 1 == a))
        continue;  // bonded
      pair_contact(a, b, dt);
    }
  }
  for (auto it = pair_shear_.begin(); it != pair_shear_.end();)
    it = it->second.stamp == stamp_ ? std::next(it) : pair_shear_.erase(it);

  const ContactLaw rigid = sphere_rigid_law(r, props_.young_modulus, props_.poisson_ratio,
                                            props_.damping_ratio, props_.friction);
  const Eigen::Matrix3d rt = hull.rotation.transpose();
  for (std::size_t e = 0; e < x.size(); ++e) {
    if (held(role[e])) continue;
    if (props_.floor_z) {  // element against the ground
      const double delta = r - (x[e].z() - *props_.floor_z);
      if (delta > 0) {
        const Eigen::Vector3d n(0, 0, 1);
        double fn = 0;
        const Eigen::Vector3d f = contact_force(rigid, delta, n, v[e] - w[e].cross(r * n), mass_,
                                                ground_shear_[e], dt, fn);
        force_[e] += f;
        moment_[e] += (-r * n).cross(f);
      } else {
        ground_shear_[e].setZero();
      }
    }
    if (hull.geometry) {  // element against the hull
      const Hull& h = hull.geometry->hull();
      const Eigen::Vector3d pb = rt * (x[e] - hull.origin);
      bool near = std::abs(pb.x()) < 0.5 * h.length + r && std::abs(pb.y()) < 0.5 * h.breadth + r &&
                  pb.z() > -r && pb.z() < h.height + r;
      const double delta = near ? r - hull.geometry->signed_distance(pb) : 0.0;
      if (delta > 0) {
        const Eigen::Vector3d n = hull.rotation * hull.geometry->normal(pb);
        const Eigen::Vector3d contact = x[e] - r * n;
        const Eigen::Vector3d vrel = v[e] - w[e].cross(r * n) - hull.point_velocity(contact);
        double fn = 0;
        const Eigen::Vector3d f =
            contact_force(rigid, delta, n, vrel, mass_, hull_shear_[e], dt, fn);
        force_[e] += f;
        moment_[e] += (-r * n).cross(f);
        loads.hull_force -= f;
        loads.hull_torque += (contact - hull.cog).cross(-f);
      } else {
        hull_shear_[e].setZero();
      }
    }
  }
}

LineLoads LineSystem::step(double dt, const Eigen::Vector3d& g, const HullFrame& hull) {
  LineLoads loads;
  for (std::size_t e = 0; e < x.size(); ++e) {
    force_[e].setZero();
    moment_[e].setZero();
  }
  bond_forces(dt);
  contact_forces(dt, hull, loads);
  const double r = props_.radius, volume = 4.0 / 3.0 * kPi * r * r * r, area = kPi * r * r;
  for (std::size_t e = 0; e < x.size(); ++e) {
    if (!std::isfinite(force_[e].squaredNorm() + moment_[e].squaredNorm())) {
      if (failure_.empty()) failure_ = "non-finite force on mooring element " + std::to_string(e);
      return loads;
    }
    switch (role[e]) {
      case ElementRole::Fairlead:
        loads.hull_force += force_[e];
        loads.hull_torque += (x[e] - hull.cog).cross(force_[e]);
        continue;
      case ElementRole::Anchor:
        loads.anchor_force += force_[e];
        continue;
      case ElementRole::Free:
        break;
    }
    Eigen::Vector3d f = force_[e] + mass_ * g;
    if (props_.fluid_density > 0 && wet[e] > 0) {  // buoyancy and Morison drag
      const Eigen::Vector3d u = fluid_velocity[e] - v[e];
      f += wet[e] * props_.fluid_density *
           (-volume * g + 0.5 * props_.drag_coefficient * area * u.norm() * u);
    }
    v[e] += dt / mass_ * f;
    x[e] += dt * v[e];
    w[e] += dt / inertia_ * moment_[e];
  }
  return loads;
}

double LineSystem::max_frequency() const {
  double w2 = 0;
  const double nu = props_.poisson_ratio;
  for (const LineBond& b : bonds) {
    if (b.broken) continue;
    w2 = std::max(w2, 4.0 * b.stiffness / mass_);
    if (b.pinned) continue;
    const double ks = b.stiffness / (2.0 * (1.0 + nu));
    const double k_rot = b.stiffness * props_.radius * props_.radius / 4.0 +
                         ks * 0.25 * b.rest_length * b.rest_length;
    w2 = std::max(w2, 4.0 * k_rot / inertia_);
  }
  // Contacts: the Hertz tangent stiffness at an overlap of a tenth of the radius, against a rigid
  // wall.
  const ContactLaw rigid = sphere_rigid_law(props_.radius, props_.young_modulus, nu, 0, 0);
  w2 = std::max(w2, rigid.stiffness(0.1 * props_.radius) / mass_);
  return std::sqrt(w2);
}

double LineSystem::energy(const Eigen::Vector3d& g) const {
  double e = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (held(role[k])) continue;
    e += 0.5 * mass_ * v[k].squaredNorm() + 0.5 * inertia_ * w[k].squaredNorm() -
         mass_ * g.dot(x[k]);
  }
  const double nu = props_.poisson_ratio, r = props_.radius;
  for (const LineBond& b : bonds) {
    if (b.broken) continue;
    const double s = (x[b.j] - x[b.i]).norm() - b.rest_length;
    if (s > 0) e += 0.5 * b.stiffness * s * s;
    if (b.pinned) continue;
    const double ks = b.stiffness / (2.0 * (1.0 + nu));
    const Eigen::Vector3d n = (x[b.j] - x[b.i]).normalized();
    const double twist = b.rotation.dot(n);
    const Eigen::Vector3d bend = b.rotation - twist * n;
    e += 0.5 * ks * b.shear.squaredNorm() + 0.5 * b.stiffness * r * r / 4.0 * bend.squaredNorm() +
         0.5 * ks * r * r / 2.0 * twist * twist;
  }
  return e;
}

int LineSystem::broken_lines() const {
  int n = 0;
  for (int l = 0; l < lines(); ++l) {
    bool broken = false;
    for (std::uint32_t b = bond_first_[l]; b < bond_last_[l]; ++b)
      broken = broken || bonds[b].broken;
    n += broken ? 1 : 0;
  }
  return n;
}

double LineSystem::fairlead_tension(int l) const {
  return bond_last_[l] > bond_first_[l] ? bonds[bond_last_[l] - 1].tension : 0.0;
}

double LineSystem::anchor_tension(int l) const {
  return bond_last_[l] > bond_first_[l] ? bonds[bond_first_[l]].tension : 0.0;
}

double LineSystem::max_strain(int l) const {
  double s = 0;
  for (std::uint32_t b = bond_first_[l]; b < bond_last_[l]; ++b) s = std::max(s, bonds[b].strain);
  return s;
}

}  // namespace shelter
