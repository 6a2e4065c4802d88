#include "effects/body/rigid_body_6dof.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/series_signal.h"
#include "effects/body/shelter_hull.h"
#include "effects/state_fields.h"
#include "scene/hull_geometry.h"

namespace shelter {

std::vector<StageAccess> RigidBody6dof::access() const {
  using namespace field;
  StageAccess init{kStageInit, {kBodyPos}, {}, {kBodyMotion, kBodyState, kSeriesNames}};
  // Advance: the body over the step under the last force pass's load (none without fluid,
  // where it also sets dt); its ground contact and mooring are evaluated inside.
  StageAccess advance{kStageAdvance, {kBodyState, kClock}, {kBodyState, kBodySupport}, {kUnstable}};
  if (fluid_)
    advance.reads.insert(advance.reads.end(), {kBodyForce, kDt});
  else
    advance.writes.push_back(kDt);
  std::vector<StageAccess> a = {init,
                                advance,
                                {kStagePreForce, {kBodyState}, {kBodyPos, kBodyMotion}, {}},
                                {kStagePostStep, {kBodyState, kClock}, {}, {kSeriesRow}}};
  // isph: the velocity correction from the load summed over the solved pressure.
  if (implicit_)
    a.push_back({kStageCorrect, {kBodyForce, kBodyState, kDt}, {kBodyState}, {kUnstable}});
  return a;
}

RigidBody6dof::RigidBody6dof(const Scene& s)
    : gravity_(0, 0, -s.fluid.gravity),
      applied_force_(s.shelter->applied_force[0], s.shelter->applied_force[1],
                     s.shelter->applied_force[2]),
      domain_(s.domain.box),
      t_end_(s.time.end),
      fluid_(has_fluid(s)),
      implicit_(fluid_ && s.fluid.scheme == "isph") {
  const HullGeometry g(s.shelter->hull);
  body_.mass = s.shelter->mass;
  body_.inertia_body = g.inertia(s.shelter->mass);
  cog_local_ = g.centroid();
  const HullPose pose = initial_hull_pose(s);
  body_.q = Eigen::Quaterniond(pose.rotation);
  body_.x = pose.origin + pose.rotation * cog_local_;
}

void RigidBody6dof::connect(const std::vector<Effect*>& all) {
  for (Effect* e : all)
    if (auto* load = dynamic_cast<BodyLoad*>(e)) loads_.push_back(load);
}

void RigidBody6dof::init(SimState& st) {
  st.body_local.clear();
  const Eigen::Matrix3d rt = body_.rotation().transpose();
  for (const auto& p : st.body.pos) st.body_local.push_back(rt * (p - body_.x));
  st.body.motion.assign(st.body.size(), Eigen::Vector3d::Zero());
  st.body.accel.assign(st.body.size(), Eigen::Vector3d::Zero());
  st.body_cog = body_.x;
  for (const char* c : {"x", "y", "z", "roll", "pitch", "yaw", "ax", "ay", "az"})
    st.series_names.push_back(c);
}

void RigidBody6dof::run(Stage stage, SimState& st) {
  if (stage == kStageAdvance) advance(st);
  if (stage == kStagePreForce) move_particles(st);
  if (stage == kStageCorrect) correct(st);
  if (stage == kStagePostStep && st.sample_now) {
    const Eigen::Vector3d rpy = body_.roll_pitch_yaw_deg();
    // The mean acceleration since the last sample, as an accelerometer integrates it: a
    // sample of the instantaneous value would alias the solid sub-steps' contact ringing.
    const Eigen::Vector3d a = st.t > t_sampled_
                                  ? Eigen::Vector3d((body_.v - v_sampled_) / (st.t - t_sampled_))
                                  : body_.acceleration;
    v_sampled_ = body_.v;
    t_sampled_ = st.t;
    st.pending_row.insert(st.pending_row.end(), {body_.x.x(), body_.x.y(), body_.x.z(), rpy.x(),
                                                 rpy.y(), rpy.z(), a.x(), a.y(), a.z()});
  }
}

void RigidBody6dof::advance(SimState& st) {
  if (!fluid_) st.dt = std::min(1e-3, std::max(t_end_ - st.t, 1e-12));  // no fluid to set the step
  double omega = 0;
  for (const BodyLoad* l : loads_) omega = std::max(omega, l->stiffest_frequency(body_));
  const double dt_solid = omega > 0 ? 0.2 / omega : st.dt;
  const int n = std::max(1, static_cast<int>(std::ceil(st.dt / dt_solid - 1e-9)));
  const double h = st.dt / n;
  Eigen::Vector3d ground_sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d f = st.body_force + body_.mass * gravity_ + applied_force_, t = st.body_moment,
                    ground = Eigen::Vector3d::Zero();
    for (BodyLoad* l : loads_) l->add_load(body_, h, f, t, ground);
    body_.step(h, f, t);
    ground_sum += ground;
    for (int a = 0; a < 3; ++a) a_max_[a] = std::max(a_max_[a], std::abs(body_.acceleration[a]));
  }
  substeps_ += n;
  st.body_support = ground_sum / n;
  const Eigen::Matrix3d r = body_.rotation();
  st.body_rotation = r;
  st.body_origin = body_.x - r * cog_local_;
  st.body_cog = body_.x;
  st.body_velocity = body_.v;
  st.body_omega = body_.omega();
  if (!std::isfinite(body_.x.squaredNorm() + body_.v.squaredNorm() +
                     body_.angular_momentum.squaredNorm()))
    return st.fail("non-finite shelter state");
  if (std::abs(body_.q.norm() - 1.0) > 1e-9)
    return st.fail("shelter attitude quaternion lost its unit norm");
  for (int a = 0; a < 3; ++a)
    if (body_.x[a] < domain_.min[a] || body_.x[a] > domain_.max[a])
      return st.fail(std::string("the shelter left the domain through ") +
                     static_cast<char>('x' + a) + (body_.x[a] < domain_.min[a] ? "-" : "+"));
  const Eigen::Vector3d rpy = body_.roll_pitch_yaw_deg();
  for (int a = 0; a < 3; ++a) angle_max_[a] = std::max(angle_max_[a], std::abs(rpy[a]));
  if (implicit_) {
    coupling_.active = true;
    coupling_.mass = body_.mass;
    coupling_.inertia_world = r * body_.inertia_body * r.transpose();
    coupling_.force_held = st.body_force;
    coupling_.moment_held = st.body_moment;
  }
}

void RigidBody6dof::correct(SimState& st) {
  if (st.unstable || !coupling_.active) return;
  const Eigen::Vector3d df = st.body_force - coupling_.force_held;
  const Eigen::Vector3d dm = st.body_moment - coupling_.moment_held;
  body_.v += (st.dt / body_.mass) * df;
  body_.angular_momentum += st.dt * dm;
  body_.acceleration += df / body_.mass;
  body_.angular_acceleration += coupling_.inertia_world.ldlt().solve(dm);
  for (int a = 0; a < 3; ++a) a_max_[a] = std::max(a_max_[a], std::abs(body_.acceleration[a]));
  st.body_velocity = body_.v;
  st.body_omega = body_.omega();
  if (!std::isfinite(body_.v.squaredNorm() + body_.angular_momentum.squaredNorm()))
    st.fail("non-finite shelter velocity after the coupled pressure solve");
}

void RigidBody6dof::move_particles(SimState& st) {
  WallParticles& b = st.body;
  if (b.size() == 0) return;
  const Eigen::Matrix3d r = body_.rotation();
  const Eigen::Vector3d w = body_.omega(), alpha = body_.angular_acceleration;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Eigen::Vector3d arm = r * st.body_local[i];
    b.pos[i] = body_.x + arm;
    b.motion[i] = body_.v + w.cross(arm);
    b.accel[i] = body_.acceleration + alpha.cross(arm) + w.cross(w.cross(arm));
  }
  CellGrid::sort_order(st.geometry, b.pos, order_, cells_, counts_);
  permute_field(b.pos, order_);
  permute_field(b.motion, order_);
  permute_field(b.accel, order_);
  permute_field(st.body_local, order_);
  if (!b.ghost.empty()) permute_field(b.ghost, order_);
  st.body_grid.bin_sorted(st.geometry, b.pos);
}

void RigidBody6dof::add_metrics(const SimState& st, std::map<std::string, double>& metrics) const {
  const double g = gravity_.norm() > 0 ? gravity_.norm() : 9.81;
  // Peaks as the seed's motion sensor reads them: through the stated low-pass; a line coming
  // taut or the keel touching down rings at the contact's frequency, which no occupant feels.
  // The cut-off at two more values shows how the metric depends on it (docs/solver.md).
  const auto t = series_column(st, "t");
  const char* names[3] = {"ax", "ay", "az"};
  for (int a = 0; a < 3; ++a) {
    const auto series = series_column(st, names[a]);
    const std::string name = names[a];
    const std::pair<double, const char*> cutoffs[] = {{kAccelCutoffHz, "_max_g"},
                                                      {0.5 * kAccelCutoffHz, "_max_g_5hz"},
                                                      {2.0 * kAccelCutoffHz, "_max_g_20hz"}};
    for (const auto& [cutoff, suffix] : cutoffs) {
      double peak = 0;
      for (double v : low_pass(t, series, cutoff)) peak = std::max(peak, std::abs(v));
      metrics[name + suffix] = peak / g;
    }
    metrics[name + "_max_g_raw"] = a_max_[a] / g;
  }
  metrics["accel_cutoff_hz"] = low_pass_applies(t, kAccelCutoffHz) ? kAccelCutoffHz : 0.0;
  metrics["roll_max_deg"] = angle_max_[0];
  metrics["pitch_max_deg"] = angle_max_[1];
  metrics["yaw_max_deg"] = angle_max_[2];
  metrics["solid_substeps"] = static_cast<double>(substeps_);
}

}  // namespace shelter
