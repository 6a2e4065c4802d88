#include "effects/body/body_output.h"

#include <algorithm>
#include <cmath>

#include "core/series_signal.h"
#include "core/sustained_peak.h"
#include "effects/body/design_code_loads.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> BodyOutput::access() const {
  using namespace field;
  // Every step (it integrates the loads over the output interval). Without fluid there is no
  // fluid load to read (st.body_force stays zero).
  StageAccess post{kStagePostStep, {kDt, kClock}, {}, {kSeriesRow}};
  if (fluid_) post.reads.push_back(kBodyForce);
  if (!fixed_) post.reads.push_back(kBodySupport);
  return {{kStageInit, {}, {}, {kSeriesNames}}, post};
}

BodyOutput::BodyOutput(const Scene& s)
    : geometry_(s.shelter->hull),
      heading_rad_(s.shelter->heading_deg * M_PI / 180.0),
      rho_g_(s.fluid.density * s.fluid.gravity),
      gravity_(s.fluid.gravity),
      dp_(s.resolution.dp),
      dry_depth_(2.0 * s.resolution.dp),
      fixed_(s.shelter->support == Support::Fixed),
      fluid_(has_fluid(s)) {
  if (s.tsunami && s.scale) target_ = model_bore(*s.tsunami, *s.scale, s.fluid.gravity);
}

void BodyOutput::init(SimState& st) {
  for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz", "support_x", "support_y"})
    st.series_names.push_back(c);
}

void BodyOutput::run(Stage, SimState& st) {
  // Held fixed, the whole horizontal load goes to the ground through the dynamometer; a free
  // shelter loads the ground through its contact.
  const Eigen::Vector3d support = fixed_ ? st.body_force : st.body_support;
  // Each sample is the mean load since the last one, as a dynamometer integrates it: a sample
  // of one step's load would alias the one-step spikes (acoustic, and the safeguard's impulse).
  if (st.dt > 0) {
    impulse_ += st.dt * st.body_force;
    moment_impulse_ += st.dt * st.body_moment;
    support_impulse_ += st.dt * support;
    elapsed_ += st.dt;
  }
  if (!st.sample_now) return;
  const Eigen::Vector3d f = elapsed_ > 0 ? Eigen::Vector3d(impulse_ / elapsed_) : st.body_force;
  const Eigen::Vector3d m =
      elapsed_ > 0 ? Eigen::Vector3d(moment_impulse_ / elapsed_) : st.body_moment;
  const Eigen::Vector3d sup = elapsed_ > 0 ? Eigen::Vector3d(support_impulse_ / elapsed_) : support;
  impulse_.setZero();
  moment_impulse_.setZero();
  support_impulse_.setZero();
  elapsed_ = 0;
  st.pending_row.insert(st.pending_row.end(),
                        {f.x(), f.y(), f.z(), m.x(), m.y(), m.z(), sup.x(), sup.y()});
}

double BodyOutput::wet_volume(double depth) const {
  // The side profile's length at each height, midpoint rule: the volume below z = depth.
  constexpr int kCells = 400;
  const double dz = depth / kCells;
  double v = 0;
  for (int k = 0; k < kCells; ++k) {
    const double z = (k + 0.5) * dz;
    v += std::max(0.0, geometry_.stern_x(z) - geometry_.bow_x(z)) * dz;
  }
  return geometry_.hull().breadth * v;
}

void BodyOutput::add_metrics(const SimState& st, std::map<std::string, double>& metrics) const {
  const auto t = series_column(st, "t"), fx_raw = series_column(st, "fx");
  const auto sx_raw = series_column(st, "support_x"), sy_raw = series_column(st, "support_y");
  const auto depth = series_column(st, "front"), u = series_column(st, "front_u");
  const auto toe = series_column(st, "toe"), toe_u = series_column(st, "toe_u");
  metrics["capacity_m3"] = geometry_.volume();
  // Where the trial sits on the accuracy-cost study's axis (docs/accuracy-cost.md).
  metrics["dp_over_length"] = dp_ / geometry_.hull().length;
  if (t.empty()) return;
  // Peaks are read from the force as a dynamometer of kFilterS response would see it: a
  // centred moving average of the interval-mean samples (fx_max_raw: their unfiltered peak).
  const auto fx = moving_average(t, fx_raw, kFilterS);
  const auto sx = moving_average(t, sx_raw, kFilterS), sy = moving_average(t, sy_raw, kFilterS);
  double fx_max_raw = -1e300;
  for (double v : fx_raw) fx_max_raw = std::max(fx_max_raw, v);
  metrics["fx_max_raw"] = fx_max_raw;
  double fx_max = -1e300, support_max = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    fx_max = std::max(fx_max, fx[i]);
    support_max = std::max(support_max, std::hypot(sx[i], sy[i]));
  }
  // Impact window: from the first sample at 10% of the peak force to the end of the run.
  std::size_t open = 0;
  while (open < t.size() && fx[open] < kWindowOpen * fx_max) ++open;
  double fx_sum = 0, support_sum = 0;
  for (std::size_t i = open; i < t.size(); ++i) {
    fx_sum += fx[i];
    support_sum += std::hypot(sx[i], sy[i]);
  }
  const double n = static_cast<double>(std::max<std::size_t>(t.size() - open, 1));
  metrics["fx_max"] = fx_max;
  metrics["fx_mean"] = fx_sum / n;
  metrics["support_max"] = support_max;
  metrics["support_mean"] = support_sum / n;
  metrics["impact_start_s"] = open < t.size() ? t[open] : t.back();
  const SustainedPeaks sustained = sustained_peaks(t, fx_raw, sx_raw, sy_raw);
  metrics["fx_max_100ms"] = sustained.fx;
  if (!sx_raw.empty()) metrics["support_max_100ms"] = sustained.support;
  // The share of the fluid's impulse on the hull, integral of Fx dt (trapezoid over the
  // samples), that came through the wall_contact safeguard (included in Fx).
  double impulse_x = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    impulse_x += 0.5 * (fx_raw[i] + fx_raw[i - 1]) * (t[i] - t[i - 1]);
  metrics["fx_impulse_ns"] = impulse_x;
  metrics["hull_contact_impulse_x_ns"] = st.hull_contact_impulse.x();
  metrics["hull_contact_impulse_ratio"] =
      std::abs(impulse_x) > 0 ? std::abs(st.hull_contact_impulse.x()) / std::abs(impulse_x) : 0.0;
  // Incident bore (seed §4.1): H2 and U2 at the toe gauge, mean depth and speed over the
  // kToeWindowS before the impact starts, when nothing the hull reflects can have reached it.
  const double t_impact = open < t.size() ? t[open] : t.back();
  double h2 = 0, u2 = 0, n_toe = 0;
  for (std::size_t i = 0; i < toe.size(); ++i)
    if (t[i] >= t_impact - kToeWindowS && t[i] <= t_impact) {
      h2 += toe[i];
      u2 += toe_u[i];
      n_toe += 1;
    }
  if (n_toe > 0) {
    h2 /= n_toe;
    u2 /= n_toe;
  }
  metrics["h2"] = h2;
  metrics["u2"] = u2;
  // How close the bore came to the design tsunami's (its first guess, scene/design_tsunami.h).
  if (target_) {
    metrics["h2_target"] = target_->h2;
    metrics["u2_target"] = target_->u2;
    metrics["h2_error"] = h2 / target_->h2 - 1;
    metrics["u2_error"] = u2 / target_->u2 - 1;
  }
  // The incident bore's largest momentum flux per width, (h u^2)max, up to the impact: what the
  // design codes' drag is computed from (design_code_loads.h).
  double hu2_max = 0;
  for (std::size_t i = 0; i < toe.size() && t[i] <= t_impact; ++i)
    hu2_max = std::max(hu2_max, toe[i] * toe_u[i] * toe_u[i]);
  metrics["hu2_max_m3ps2"] = hu2_max;
  // At the hull's upstream edge: the highest depth, and the highest speed while wet.
  double h2_local = 0, u2_local = 0;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    h2_local = std::max(h2_local, depth[i]);
    if (depth[i] > dry_depth_) u2_local = std::max(u2_local, u[i]);
  }
  metrics["h2_local"] = h2_local;
  metrics["u2_local"] = u2_local;
  // Mean attitude over the impact window, as the seed averages pitch (Fig. 13).
  for (const char* angle : {"roll", "pitch"}) {
    const auto a = series_column(st, angle);
    if (a.empty()) continue;
    double sum = 0;
    for (std::size_t i = open; i < a.size(); ++i) sum += std::abs(a[i]);
    metrics[std::string(angle) + "_mean_deg"] = sum / n;
  }
  const Hull& hull = geometry_.hull();
  const double width = hull.length * std::abs(std::sin(heading_rad_)) +
                       hull.breadth * std::abs(std::cos(heading_rad_));
  const double a_front = width * std::min(hull.height, h2);
  metrics["a_front_m2"] = a_front;
  if (h2 > dry_depth_) {
    const double scale = rho_g_ * h2 * a_front;
    metrics["fx_max_star"] = fx_max / scale;
    metrics["fx_mean_star"] = metrics["fx_mean"] / scale;
    metrics["support_max_star"] = support_max / scale;
    metrics["support_mean_star"] = metrics["support_mean"] / scale;
    metrics["fx_max_100ms_star"] = sustained.fx / scale;
    if (!sx_raw.empty()) metrics["support_max_100ms_star"] = sustained.support / scale;
    CodeLoadInputs in;
    in.rho = rho_g_ / gravity_;
    in.g = gravity_;
    in.width = width;
    in.height = hull.height;
    in.h = h2;
    in.hu2_max = hu2_max;
    in.wet_volume = wet_volume(std::min(h2, hull.height));
    add_code_load_metrics(code_loads(in), fx_max, metrics);
  }
}

}  // namespace shelter
