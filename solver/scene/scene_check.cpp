#include "scene/scene_check.h"

#include <algorithm>
#include <cmath>

#include "scene/design_tsunami.h"
#include "scene/mooring_layout.h"
#include "scene/scene_estimate.h"
#include "scene/scene_fields.h"

namespace shelter {

namespace {

bool inside(const Box& inner, const Box& outer) {
  const double tol = 1e-9;
  for (int a = 0; a < 3; ++a)
    if (inner.min[a] < outer.min[a] - tol || inner.max[a] > outer.max[a] + tol) return false;
  return true;
}

/// Half extents in plan of the hull's footprint after its heading.
std::array<double, 2> footprint_half(const Shelter& sh) {
  const double a = sh.heading_deg * M_PI / 180.0;
  const double hl = 0.5 * sh.hull.length, hb = 0.5 * sh.hull.breadth;
  return {hl * std::abs(std::cos(a)) + hb * std::abs(std::sin(a)),
          hl * std::abs(std::sin(a)) + hb * std::abs(std::cos(a))};
}

/// Distance from the toe of the slope, where H2 is measured, to the shelter's centre (seed §4.1).
constexpr double kSeedToeDistance = 0.95;

void check_shelter(JsonReader& r, Scene& s) {
  if (!s.shelter) return;
  const Shelter& sh = *s.shelter;
  const auto& d = s.domain.box;
  const auto half = footprint_half(sh);
  for (int a = 0; a < 2; ++a)
    if (sh.position[a] - half[a] < d.min[a] || sh.position[a] + half[a] > d.max[a])
      r.fail("/shelter/position/" + std::to_string(a),
             "the hull's footprint lies outside the domain");
  if (d.min[2] + sh.elevation + sh.hull.height > d.max[2])
    r.fail("/shelter/elevation", "the hull reaches above the domain");
  if (body_spacing(s) > 0.5 * std::min({sh.hull.length, sh.hull.breadth, sh.hull.height}))
    r.fail("/resolution/dp_body", "must be at most half the hull's smallest dimension");
  // Two bore gauges unless the scene places them: `toe`, toe_distance upstream of the hull's
  // centre (where the seed measures H2), and `front`, just upstream of the hull's footprint.
  auto add_bore_gauge = [&](const std::string& name, double x) {
    for (const auto& p : s.probes)
      if (p.name == name) return;
    Probe gauge;
    gauge.name = name;
    gauge.kind = ProbeKind::Bore;
    gauge.at = {std::max(x, d.min[0]), sh.position[1], 0.0};
    s.probes.push_back(gauge);
  };
  if (sh.toe_distance && sh.position[0] - *sh.toe_distance < d.min[0])
    r.fail("/shelter/toe_distance", "puts the `toe` gauge upstream of the domain");
  add_bore_gauge("toe", sh.position[0] - sh.toe_distance.value_or(kSeedToeDistance));
  add_bore_gauge("front", std::max(d.min[0], sh.position[0] - half[0] - 2.0 * smoothing_length(s)));
}

void check_mooring(JsonReader& r, const Scene& s) {
  const bool moored = s.shelter && s.shelter->support == Support::Moored;
  if (moored && !s.mooring) r.fail("/mooring", "is required when /shelter/support is \"moored\"");
  if (!s.shelter && s.mooring)
    r.fail("/mooring", "a mooring needs a shelter (/shelter with \"support\": \"moored\")");
  if (!moored || !s.mooring) return;
  const auto& d = s.domain.box;
  const Mooring& m = *s.mooring;
  if (m.layout != "explicit" && s.shelter->elevation >= m.line_length * (1.0 - m.slack))
    r.fail("/mooring/line_length", "is too short to reach the ground from a keel " +
                                       number_text(s.shelter->elevation) + " m above it");
  const auto anchorages = mooring_anchorages(s);
  for (std::size_t i = 0; i < anchorages.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (anchorages[i].anchor[a] < d.min[a] || anchorages[i].anchor[a] > d.max[a]) {
        const std::string where = m.layout == "explicit" ? "/mooring/lines/" + std::to_string(i) +
                                                               "/anchor/" + std::to_string(a)
                                                         : "/mooring/line_length";
        r.fail(where, "puts the anchor of line " + std::to_string(i + 1) + " outside the domain (" +
                          std::string(1, kAxisNames[a]) + " = " +
                          number_text(anchorages[i].anchor[a]) + ")");
        break;
      }
}

void check_geometry(JsonReader& r, const Scene& s, const SceneLimits& limits) {
  const auto& d = s.domain.box;
  const double dp = s.resolution.dp;
  if (!(dp > 0)) return;
  double smallest = 1e300;
  for (int a = 0; a < 3; ++a) smallest = std::min(smallest, d.max[a] - d.min[a]);
  if (dp > smallest)
    r.fail("/resolution/dp", "is larger than the domain (" + number_text(dp) +
                                 " > smallest extent " + number_text(smallest) + ")");
  for (std::size_t i = 0; i < s.fluid.columns.size(); ++i)
    if (!inside(s.fluid.columns[i], d))
      r.fail("/fluid/columns/" + std::to_string(i), "lies outside the domain");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (!inside(s.obstacles[i], d))
      r.fail("/obstacles/" + std::to_string(i), "lies outside the domain");
  if (s.fluid.still_water_depth && *s.fluid.still_water_depth > d.max[2] - d.min[2])
    r.fail("/fluid/still_water_depth", "is deeper than the domain");
  const double cell = 2.0 * smoothing_length(s);
  for (int a = 0; a < 3; ++a)
    if (s.domain.periodic[a] && (d.max[a] - d.min[a]) < 3.0 * cell)
      r.fail("/domain/periodic", std::string("periodic extent along ") + kAxisNames[a] +
                                     " must be at least 3 kernel supports (" +
                                     number_text(3 * cell) + " m)");
  if (!has_fluid(s) && !s.shelter)
    r.fail("/fluid/columns",
           "the scene has nothing to simulate: give a water column or a still water depth");
  const double n = estimate_particles(s);
  if (n > limits.max_particles)
    r.fail("/resolution/dp",
           "gives about " + number_text(std::round(n)) + " particles, over the cap of " +
               number_text(limits.max_particles) + "; use a coarser dp or a smaller domain");
}

}  // namespace

void check_scene(JsonReader& r, Scene& s, const SceneLimits& limits) {
  // A design tsunami sets the column's height before anything is checked against it.
  if (r.ok()) apply_design_tsunami(r, s);
  if (r.ok()) check_shelter(r, s);
  // Every support kind runs under either scheme: under isph a free or moored hull is coupled
  // monolithically (effects/isph/isph_body_rows.h), as the added mass of a light hull requires.
  if (r.ok()) check_mooring(r, s);
  // A fixed or free shelter keeps a valid mooring section unused (so one study can compare
  // support kinds); it is not part of the resolved scene, whose hash is the unmoored one.
  if (r.ok() && s.mooring && s.shelter->support != Support::Moored) s.mooring.reset();
  if (r.ok()) check_geometry(r, s, limits);
}

}  // namespace shelter
