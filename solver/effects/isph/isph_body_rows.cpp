#include "effects/isph/isph_body_rows.h"

#include <cmath>

namespace shelter {

bool IsphBodyRows::prepare(const SimState& st, const BodyCoupling& body,
                           const std::vector<int>& row_fluid, const std::vector<int>& row_body,
                           const std::vector<double>& p_surface, double dt, int first) {
  const WallParticles& b = st.body;
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  first_ = first;
  dt_ = dt;
  mass_ = body.mass;
  inertia_ = body.inertia_world;
  slot_.assign(static_cast<std::size_t>(first), -1);
  cols_.clear();
  cf_.clear();
  ct_.clear();
  Eigen::Vector3d known_force = Eigen::Vector3d::Zero(), known_moment = Eigen::Vector3d::Zero();
  auto accumulate = [&](int col, const Eigen::Vector3d& c, const Eigen::Vector3d& arm) {
    int& s = slot_[static_cast<std::size_t>(col)];
    if (s < 0) {
      s = static_cast<int>(cols_.size());
      cols_.push_back(col);
      cf_.push_back(Eigen::Vector3d::Zero());
      ct_.push_back(Eigen::Vector3d::Zero());
    }
    cf_[s] += c;
    ct_[s] += arm.cross(c);
  };
  // fluid_body_force's sum, term by term: for a hull particle b and fluid particle f with
  // r = x_b - x_f, the force on b is -m_f m_b F(r) (p_f + p_b) / (rho_f rho_b) r.
  const double mm = f.mass * b.mass;
  double sum_w = 0;
  long hull_rows = 0;
  for (std::size_t i = 0; i < row_body.size(); ++i) {
    if (row_body[i] < 0) continue;
    const Eigen::Vector3d arm = b.pos[i] - st.body_cog;
    const double inv_rhob = 1.0 / b.rho[i];
    Eigen::Vector3d own = Eigen::Vector3d::Zero();
    st.fluid_grid.for_each_near(
        b.pos[i], k.support(), f.pos, [&](std::uint32_t a, const Eigen::Vector3d& r, double r2) {
          const double q = std::sqrt(r2);
          sum_w += k.value(q);
          const Eigen::Vector3d c = -(mm * k.gradient_over_r(q) * inv_rhob / f.rho[a]) * r;
          own += c;
          if (row_fluid[a] >= 0) {
            accumulate(row_fluid[a], c, arm);
          } else {
            known_force += p_surface[a] * c;
            known_moment += p_surface[a] * arm.cross(c);
          }
        });
    accumulate(row_body[i], own, arm);
    ++hull_rows;
  }
  if (hull_rows == 0 || cols_.empty()) return false;
  double area_force = 0, area_moment = 0;
  for (std::size_t s = 0; s < cols_.size(); ++s) {
    area_force += cf_[s].norm();
    area_moment += ct_[s].norm();
  }
  // A hull row weighs a pressure error dp as sum_f W dp; the force rows as area_force dp.
  const double mean_w = sum_w / static_cast<double>(hull_rows);
  scale_force_ = area_force > 0 ? mean_w / area_force : 1.0;
  scale_moment_ = area_moment > 0 ? mean_w / area_moment : 1.0;
  Eigen::Vector3d contact_force = Eigen::Vector3d::Zero(), contact_moment = Eigen::Vector3d::Zero();
  if (dt > 0) {
    contact_force = st.hull_contact_step_impulse / dt;
    contact_moment = st.hull_contact_step_moment / dt;
  }
  rhs_force_ = known_force + contact_force - body.force_held;
  rhs_moment_ = known_moment + contact_moment - body.moment_held;
  return true;
}

void IsphBodyRows::add_hull_columns(const Eigen::Vector3d& arm, const Eigen::Vector3d& s, double c,
                                    RowEntries& e) const {
  const Eigen::Vector3d turn = arm.cross(s);  // (dOmega x arm) . s = dOmega . (arm x s)
  for (int a = 0; a < 3; ++a) {
    e.add(first_ + a, c * s[a]);
    e.add(first_ + 3 + a, c * turn[a]);
  }
}

void IsphBodyRows::row(int k, RowEntries& e, double& rhs) const {
  const bool force = k < 3;
  const int a = force ? k : k - 3;
  const double scale = force ? scale_force_ : scale_moment_;
  if (force) {
    e.add(first_ + a, scale * mass_ / dt_);
  } else {
    for (int c = 0; c < 3; ++c)
      if (c == a || inertia_(a, c) != 0) e.add(first_ + 3 + c, scale * inertia_(a, c) / dt_);
  }
  const std::vector<Eigen::Vector3d>& coef = force ? cf_ : ct_;
  for (std::size_t s = 0; s < cols_.size(); ++s)
    if (coef[s][a] != 0) e.add(cols_[s], -scale * coef[s][a]);
  rhs = scale * (force ? rhs_force_[a] : rhs_moment_[a]);
}

}  // namespace shelter
