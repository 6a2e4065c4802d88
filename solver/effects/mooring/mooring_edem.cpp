#include "effects/mooring/mooring_edem.h"

#include <algorithm>

#include "effects/state_fields.h"
#include "scene/mooring_layout.h"

namespace shelter {

std::vector<StageAccess> MooringEdem::access() const {
  using namespace field;
  // The lines step inside rigid_body_6dof's sub-steps (a BodyLoad); PostStep samples them.
  return {{kStageInit, {}, {}, {kSeriesNames, kCounts}},
          {kStagePostStep, {kClock}, {}, {kSeriesRow, kUnstable}}};
}

namespace {

LineProperties line_properties(const Scene& s) {
  const Mooring& m = *s.mooring;
  LineProperties p;
  p.radius = 0.5 * m.diameter;
  p.density = m.material.density;
  p.young_modulus = m.material.young_modulus;
  p.poisson_ratio = m.material.poisson_ratio;
  p.damping_ratio = m.damping_ratio;
  p.friction = m.friction;
  p.line_stiffness = m.stiffness;
  for (const Face& f : s.domain.walls)
    if (f.axis == 2 && !f.upper) p.floor_z = s.domain.box.min[2];
  return p;  // breaking and hydrodynamics are switched on by their own effects
}

}  // namespace

MooringEdem::MooringEdem(const Scene& s)
    : geometry_(s.shelter->hull),
      cog_local_(geometry_.centroid()),
      gravity_(0, 0, -s.fluid.gravity),
      lines_(line_properties(s)) {
  for (const LineAnchorage& a : mooring_anchorages(s)) {
    fairleads_.push_back(a.fairlead_body);
    lines_.add_line(initial_line_centres(a.anchor, a.fairlead, s.mooring->line_length,
                                         s.mooring->elements_per_line),
                    s.mooring->line_length, ElementRole::Anchor, ElementRole::Fairlead);
  }
  const auto n = static_cast<std::size_t>(lines_.lines());
  fairlead_sum_.assign(n, 0.0);
  anchor_sum_.assign(n, 0.0);
  tension_max_.assign(n, 0.0);
  const Mooring& m = *s.mooring;
  if (m.breaking_load)
    breaking_load_ = m.breaking_load;
  else if (m.breaking_strain)
    breaking_load_ = m.stiffness * m.line_length * *m.breaking_strain;
}

void MooringEdem::init(SimState& st) {
  for (int l = 1; l <= lines_.lines(); ++l)
    st.series_names.push_back("tension_" + std::to_string(l));
  for (int l = 1; l <= lines_.lines(); ++l)
    st.series_names.push_back("anchor_tension_" + std::to_string(l));
  st.mooring_elements = lines_.x.size();
}

double MooringEdem::stiffest_frequency(const RigidBody&) const {
  return lines_.max_frequency();
}

void MooringEdem::add_load(const RigidBody& body, double dt, Eigen::Vector3d& force,
                           Eigen::Vector3d& torque, Eigen::Vector3d& ground) {
  HullFrame hull;
  hull.geometry = &geometry_;
  hull.rotation = body.rotation();
  hull.cog = body.x;
  hull.origin = body.x - hull.rotation * cog_local_;
  hull.velocity = body.v;
  hull.omega = body.omega();
  lines_.attach(hull, fairleads_);
  const LineLoads loads = lines_.step(dt, gravity_, hull);
  force += loads.hull_force;
  torque += loads.hull_torque;
  ground += loads.anchor_force;
  for (int l = 0; l < lines_.lines(); ++l) {
    fairlead_sum_[l] += lines_.fairlead_tension(l);
    anchor_sum_[l] += lines_.anchor_tension(l);
  }
  ++substeps_;
}

void MooringEdem::run(Stage, SimState& st) {
  if (!lines_.failure().empty()) return st.fail(lines_.failure());
  const int n = lines_.lines();
  std::vector<double> fairlead(n, 0.0), anchor(n, 0.0);
  for (int l = 0; l < n && substeps_ > 0; ++l) {
    fairlead[l] = fairlead_sum_[l] / substeps_;
    anchor[l] = anchor_sum_[l] / substeps_;
    tension_max_[l] = std::max({tension_max_[l], fairlead[l], anchor[l]});
    anchor_max_ = std::max(anchor_max_, anchor[l]);
  }
  std::fill(fairlead_sum_.begin(), fairlead_sum_.end(), 0.0);
  std::fill(anchor_sum_.begin(), anchor_sum_.end(), 0.0);
  substeps_ = 0;
  if (!st.sample_now) return;
  st.pending_row.insert(st.pending_row.end(), fairlead.begin(), fairlead.end());
  st.pending_row.insert(st.pending_row.end(), anchor.begin(), anchor.end());
}

void MooringEdem::add_metrics(const SimState&, std::map<std::string, double>& metrics) const {
  double overall = 0;
  for (int l = 0; l < lines_.lines(); ++l) {
    metrics["tension_max_" + std::to_string(l + 1)] = tension_max_[l];
    overall = std::max(overall, tension_max_[l]);
  }
  metrics["tension_max"] = overall;
  metrics["anchor_tension_max"] = anchor_max_;
  metrics["lines_broken"] = lines_.broken_lines();
  metrics["mooring_lines"] = lines_.lines();
  if (breaking_load_) {
    metrics["line_breaking_load_N"] = *breaking_load_;
    if (overall > 0) metrics["mooring_safety_factor"] = *breaking_load_ / overall;
  }
}

}  // namespace shelter
