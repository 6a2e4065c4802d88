#include "scene/scene_json.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scene/json_reader.h"
#include "scene/mooring_layout.h"

namespace shelter {

using nlohmann::json;

namespace {

const char* kAxes = "xyz";

/// Probes placed by (x, y) only: they sample the whole water column.
bool is_planar(ProbeKind k) { return k == ProbeKind::Elevation || k == ProbeKind::Bore; }

bool parse_face(const std::string& s, Face& f) {
  if (s.size() != 2 || s[0] < 'x' || s[0] > 'z' || (s[1] != '-' && s[1] != '+')) return false;
  f.axis = s[0] - 'x';
  f.upper = s[1] == '+';
  return true;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void read_box(JsonReader& r, const json& j, const std::string& path, Box& box) {
  if (!r.object(j, path, {"min", "max"})) return;
  if (!j.contains("min") || !j.contains("max")) {
    r.fail(path, "needs both \"min\" and \"max\"");
    return;
  }
  bool ok = r.vec(j["min"], path + "/min", 3, box.min) & r.vec(j["max"], path + "/max", 3, box.max);
  if (!ok) return;
  for (int a = 0; a < 3; ++a)
    if (!(box.max[a] > box.min[a]))
      r.fail(path + "/max/" + std::to_string(a), std::string("must be > min along ") + kAxes[a] +
                                                      " (" + fmt(box.max[a]) +
                                                      " <= " + fmt(box.min[a]) + ")");
}

void read_column(JsonReader& r, const json& j, const std::string& path, WaterColumn& c) {
  if (!r.object(j, path, {"min", "max", "velocity"})) return;
  json box = j;
  box.erase("velocity");
  read_box(r, box, path, c);
  if (j.contains("velocity")) r.vec(j["velocity"], path + "/velocity", 3, c.velocity);
}

bool inside(const Box& inner, const Box& outer) {
  const double tol = 1e-9;
  for (int a = 0; a < 3; ++a)
    if (inner.min[a] < outer.min[a] - tol || inner.max[a] > outer.max[a] + tol) return false;
  return true;
}

void read_faces(JsonReader& r, const json& o, const std::string& key, const std::string& path,
                std::vector<Face>& out) {
  const json* arr = r.array(o, key, path);
  if (!arr) return;
  out.clear();
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string p = path + "/" + key + "/" + std::to_string(i);
    Face f;
    if (!(*arr)[i].is_string() || !parse_face((*arr)[i].get<std::string>(), f)) {
      r.fail(p, "must be a face name: one of x-, x+, y-, y+, z-, z+");
      continue;
    }
    for (const auto& g : out)
      if (g.axis == f.axis && g.upper == f.upper) r.fail(p, "face listed twice");
    out.push_back(f);
  }
}

void read_domain(JsonReader& r, const json& j, Scene& s) {
  const std::string path = "/domain";
  if (!r.object(j, path, {"min", "max", "walls", "outflow", "periodic", "wall_slip"})) return;
  std::string slip = "free";
  if (r.string(j, "wall_slip", path, slip)) {
    if (slip == "no_slip") s.domain.no_slip = true;
    else if (slip != "free") r.fail(path + "/wall_slip", "must be \"free\" or \"no_slip\"");
  }
  if (j.contains("min")) r.vec(j["min"], path + "/min", 3, s.domain.box.min);
  if (j.contains("max")) r.vec(j["max"], path + "/max", 3, s.domain.box.max);
  for (int a = 0; a < 3; ++a)
    if (!(s.domain.box.max[a] > s.domain.box.min[a]))
      r.fail(path + "/max/" + std::to_string(a),
             std::string("must be > /domain/min/") + std::to_string(a) + " (domain size along " +
                 kAxes[a] + " must be > 0)");
  read_faces(r, j, "walls", path, s.domain.walls);
  read_faces(r, j, "outflow", path, s.domain.outflow);
  for (std::size_t i = 0; i < s.domain.outflow.size(); ++i)
    for (const auto& w : s.domain.walls)
      if (w.axis == s.domain.outflow[i].axis && w.upper == s.domain.outflow[i].upper)
        r.fail(path + "/outflow/" + std::to_string(i), "face is also listed in /domain/walls");
  if (const json* arr = r.array(j, "periodic", path)) {
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const std::string p = path + "/periodic/" + std::to_string(i);
      const json& v = (*arr)[i];
      if (!v.is_string() || v.get<std::string>().size() != 1 || v.get<std::string>()[0] < 'x' ||
          v.get<std::string>()[0] > 'z') {
        r.fail(p, "must be an axis name: x, y or z");
        continue;
      }
      const int axis = v.get<std::string>()[0] - 'x';
      s.domain.periodic[axis] = true;
      for (const auto& f : s.domain.walls)
        if (f.axis == axis) r.fail(p, "a periodic axis cannot also have a wall face");
      for (const auto& f : s.domain.outflow)
        if (f.axis == axis) r.fail(p, "a periodic axis cannot also have an outflow face");
      if (axis == 2) r.fail(p, "z cannot be periodic (gravity acts along z)");
    }
  }
}

void read_fluid(JsonReader& r, const json& j, Scene& s) {
  const std::string path = "/fluid";
  if (!r.object(j, path,
                {"density", "viscosity", "scheme", "shifting", "artificial_viscosity", "density_diffusion",
                 "sound_speed", "columns", "still_water_depth", "gravity"}))
    return;
  Fluid& f = s.fluid;
  if (r.number(j, "density", path, f.density)) r.positive(f.density, path + "/density");
  if (r.number(j, "viscosity", path, f.viscosity) && f.viscosity < 0)
    r.fail(path + "/viscosity", "must be >= 0");
  if (r.string(j, "scheme", path, f.scheme) && f.scheme != "wcsph" && f.scheme != "isph")
    r.fail(path + "/scheme", "must be \"wcsph\" or \"isph\" (got \"" + f.scheme + "\")");
  f.shifting = f.scheme == "isph";  // the scheme's default, unless the file says
  if (j.contains("shifting")) {
    if (j["shifting"].is_boolean())
      f.shifting = j["shifting"].get<bool>();
    else
      r.fail(path + "/shifting", "must be true or false");
  }
  if (r.number(j, "artificial_viscosity", path, f.artificial_viscosity))
    r.in_range(f.artificial_viscosity, 0.0, 1.0, false, path + "/artificial_viscosity");
  if (r.number(j, "density_diffusion", path, f.density_diffusion))
    r.in_range(f.density_diffusion, 0.0, 1.0, false, path + "/density_diffusion");
  if (r.nullable_number(j, "sound_speed", path, f.sound_speed) && f.sound_speed)
    r.positive(*f.sound_speed, path + "/sound_speed");
  if (r.nullable_number(j, "still_water_depth", path, f.still_water_depth) && f.still_water_depth)
    r.positive(*f.still_water_depth, path + "/still_water_depth");
  if (r.number(j, "gravity", path, f.gravity) && f.gravity < 0)
    r.fail(path + "/gravity", "must be >= 0");
  if (const json* cols = r.array(j, "columns", path)) {
    f.columns.clear();
    for (std::size_t i = 0; i < cols->size(); ++i) {
      WaterColumn c;
      read_column(r, (*cols)[i], path + "/columns/" + std::to_string(i), c);
      f.columns.push_back(c);
    }
  }
}

void read_resolution(JsonReader& r, const json& j, Scene& s) {
  const std::string path = "/resolution";
  if (j.is_object() && j.contains("precision")) s.resolution.precision_given = true;
  if (!r.object(j, path, {"dp", "dp_body", "h_over_dp", "cfl", "precision", "fixed_dt"})) return;
  Resolution& res = s.resolution;
  if (r.number(j, "dp", path, res.dp)) r.positive(res.dp, path + "/dp");
  if (r.nullable_number(j, "dp_body", path, res.dp_body) && res.dp_body)
    r.positive(*res.dp_body, path + "/dp_body");
  if (r.number(j, "h_over_dp", path, res.h_over_dp))
    r.in_range(res.h_over_dp, 1.0, 3.0, false, path + "/h_over_dp");
  if (r.number(j, "cfl", path, res.cfl)) r.in_range(res.cfl, 0.0, 0.5, true, path + "/cfl");
  if (r.nullable_number(j, "fixed_dt", path, res.fixed_dt) && res.fixed_dt)
    r.positive(*res.fixed_dt, path + "/fixed_dt");
  if (r.string(j, "precision", path, res.precision) && res.precision != "single" && res.precision != "double")
    r.fail(path + "/precision", "must be \"single\" or \"double\" (got \"" + res.precision + "\")");
}

void read_probes(JsonReader& r, const json& arr, Scene& s) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string path = "/probes/" + std::to_string(i);
    const json& j = arr[i];
    if (!r.object(j, path, {"name", "kind", "at"})) continue;
    Probe p;
    std::string kind;
    r.string(j, "name", path, p.name);
    r.string(j, "kind", path, kind);
    if (p.name.empty()) r.fail(path + "/name", "is required (a non-empty name)");
    for (char c : p.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
        r.fail(path + "/name", "may hold only letters, digits and '_'");
        break;
      }
    if (p.name == "t" || p.name == "front_x") r.fail(path + "/name", "\"" + p.name + "\" is reserved");
    if (!p.name.empty() && seen.count(p.name))
      r.fail(path + "/name", "duplicate probe name (also /probes/" + std::to_string(seen[p.name]) + ")");
    seen[p.name] = i;
    if (kind == "elevation")
      p.kind = ProbeKind::Elevation;
    else if (kind == "velocity")
      p.kind = ProbeKind::Velocity;
    else if (kind == "pressure")
      p.kind = ProbeKind::Pressure;
    else if (kind == "bore")
      p.kind = ProbeKind::Bore;
    else
      r.fail(path + "/kind", "must be one of elevation, velocity, pressure, bore");
    if (!j.contains("at")) {
      r.fail(path + "/at", "is required");
    } else if (is_planar(p.kind) && j["at"].is_array() && j["at"].size() == 2) {
      Vec3d v{0, 0, 0};
      Vec3d tmp{0, 0, 0};
      if (j["at"][0].is_number() && j["at"][1].is_number()) {
        v[0] = j["at"][0].get<double>();
        v[1] = j["at"][1].get<double>();
        p.at = v;
      } else {
        r.vec(j["at"], path + "/at", 2, tmp);
      }
    } else if (r.vec(j["at"], path + "/at", 3, p.at)) {
    }
    const auto& d = s.domain.box;
    const int axes = is_planar(p.kind) ? 2 : 3;
    for (int a = 0; a < axes; ++a)
      if (p.at[a] < d.min[a] || p.at[a] > d.max[a])
        r.fail(path + "/at/" + std::to_string(a), "lies outside the domain");
    s.probes.push_back(p);
  }
}

void read_hull_end(JsonReader& r, const json& j, const std::string& path, HullEnd& e) {
  if (!r.object(j, path, {"length", "exponent"})) return;
  if (r.number(j, "length", path, e.length)) r.in_range(e.length, 0.0, 1.0, false, path + "/length");
  if (r.number(j, "exponent", path, e.exponent))
    r.in_range(e.exponent, 0.5, 20.0, false, path + "/exponent");
}

void read_shelter(JsonReader& r, const json& j, Scene& s) {
  const std::string path = "/shelter";
  if (!r.object(j, path, {"hull", "position", "elevation", "heading_deg", "mass", "support", "friction",
                           "ground_contact", "toe_distance", "applied_force"}))
    return;
  Shelter sh;
  if (j.contains("hull")) {
    const json& h = j["hull"];
    const std::string hp = path + "/hull";
    if (r.object(h, hp, {"length", "breadth", "height", "bow", "stern", "plan_rounding"})) {
      Hull& hull = sh.hull;
      if (r.number(h, "length", hp, hull.length)) r.positive(hull.length, hp + "/length");
      if (r.number(h, "breadth", hp, hull.breadth)) r.positive(hull.breadth, hp + "/breadth");
      if (r.number(h, "height", hp, hull.height)) r.positive(hull.height, hp + "/height");
      if (h.contains("bow")) read_hull_end(r, h["bow"], hp + "/bow", hull.bow);
      if (h.contains("stern")) read_hull_end(r, h["stern"], hp + "/stern", hull.stern);
      if (hull.bow.length + hull.stern.length > 1.0 + 1e-12)
        r.fail(hp + "/stern/length", "bow and stern lengths together must not exceed 1 (the hull length)");
      if (r.number(h, "plan_rounding", hp, hull.plan_rounding) && hull.plan_rounding != 0.0)
        r.fail(hp + "/plan_rounding", "plan-view rounding is not available yet; use 0");
    }
  }
  if (j.contains("position")) {
    Vec3d v{0, 0, 0};
    if (j["position"].is_array() && j["position"].size() == 2 && j["position"][0].is_number() &&
        j["position"][1].is_number()) {
      sh.position = {j["position"][0].get<double>(), j["position"][1].get<double>()};
    } else {
      r.vec(j["position"], path + "/position", 2, v);
    }
  }
  if (r.number(j, "elevation", path, sh.elevation) && sh.elevation < 0)
    r.fail(path + "/elevation", "must be >= 0 (height of the keel above the floor)");
  r.number(j, "heading_deg", path, sh.heading_deg);
  if (r.number(j, "mass", path, sh.mass)) r.positive(sh.mass, path + "/mass");
  std::string support = "fixed";
  if (r.string(j, "support", path, support)) {
    if (support == "fixed") sh.support = Support::Fixed;
    else if (support == "free") sh.support = Support::Free;
    else if (support == "moored") sh.support = Support::Moored;
    else r.fail(path + "/support", "must be \"fixed\", \"free\" or \"moored\"");
  }
  if (r.number(j, "friction", path, sh.friction) && sh.friction < 0)
    r.fail(path + "/friction", "must be >= 0");
  if (j.contains("ground_contact")) {
    const json& c = j["ground_contact"];
    const std::string cp = path + "/ground_contact";
    if (r.object(c, cp, {"modulus", "thickness", "damping_ratio"})) {
      GroundContact& g = sh.ground_contact;
      if (r.number(c, "modulus", cp, g.modulus)) r.positive(g.modulus, cp + "/modulus");
      if (r.number(c, "thickness", cp, g.thickness)) r.positive(g.thickness, cp + "/thickness");
      if (r.number(c, "damping_ratio", cp, g.damping_ratio) && (g.damping_ratio < 0 || g.damping_ratio >= 1))
        r.fail(cp + "/damping_ratio", "must be in [0, 1) (a fraction of critical damping)");
    }
  }
  if (r.nullable_number(j, "toe_distance", path, sh.toe_distance) && sh.toe_distance && *sh.toe_distance < 0)
    r.fail(path + "/toe_distance", "must be >= 0 (the toe gauge lies upstream of the hull's centre)");
  if (j.contains("applied_force")) r.vec(j["applied_force"], path + "/applied_force", 3, sh.applied_force);
  s.shelter = sh;
}

void read_line_material(JsonReader& r, const json& j, const std::string& path, LineMaterial& m) {
  if (!r.object(j, path, {"young_modulus", "poisson_ratio", "density"})) return;
  if (r.number(j, "young_modulus", path, m.young_modulus)) r.positive(m.young_modulus, path + "/young_modulus");
  if (r.number(j, "poisson_ratio", path, m.poisson_ratio) && !(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5))
    r.fail(path + "/poisson_ratio", "must be in [0, 0.5)");
  if (r.number(j, "density", path, m.density)) r.positive(m.density, path + "/density");
}

void read_mooring(JsonReader& r, const json& j, Scene& s) {
  const std::string path = "/mooring";
  if (!r.object(j, path, {"layout", "lines", "line_length", "stiffness", "diameter", "material",
                          "elements_per_line", "damping_ratio", "breaking_strain", "slack", "friction",
                          "drag_coefficient"}))
    return;
  Mooring m;
  if (r.string(j, "layout", path, m.layout) && m.layout != "corners4" && m.layout != "corners4+sides2" &&
      m.layout != "explicit")
    r.fail(path + "/layout", "must be \"corners4\", \"corners4+sides2\" or \"explicit\" (with /mooring/lines)");
  if (const json* lines = r.array(j, "lines", path)) {
    if (m.layout != "explicit") r.fail(path + "/lines", "is given only with \"layout\": \"explicit\"");
    for (std::size_t i = 0; i < lines->size(); ++i) {
      const std::string lp = path + "/lines/" + std::to_string(i);
      const json& l = (*lines)[i];
      if (!r.object(l, lp, {"fairlead", "anchor"})) continue;
      MooringLineSpec spec;
      if (!l.contains("fairlead")) r.fail(lp + "/fairlead", "is required (hull point, body frame)");
      else r.vec(l["fairlead"], lp + "/fairlead", 3, spec.fairlead);
      if (!l.contains("anchor")) r.fail(lp + "/anchor", "is required (world point)");
      else r.vec(l["anchor"], lp + "/anchor", 3, spec.anchor);
      m.lines.push_back(spec);
    }
  }
  if (m.layout == "explicit" && m.lines.empty()) r.fail(path + "/lines", "an explicit layout needs at least one line");
  if (r.number(j, "line_length", path, m.line_length)) r.positive(m.line_length, path + "/line_length");
  if (r.number(j, "stiffness", path, m.stiffness)) r.positive(m.stiffness, path + "/stiffness");
  if (r.number(j, "diameter", path, m.diameter)) r.positive(m.diameter, path + "/diameter");
  if (j.contains("material")) read_line_material(r, j["material"], path + "/material", m.material);
  double elements = m.elements_per_line;
  if (r.number(j, "elements_per_line", path, elements)) {
    if (elements != std::floor(elements) || elements < 3 || elements > 1000)
      r.fail(path + "/elements_per_line", "must be a whole number from 3 to 1000 (anchor and fairlead included)");
    else m.elements_per_line = static_cast<int>(elements);
  }
  if (r.number(j, "damping_ratio", path, m.damping_ratio)) r.in_range(m.damping_ratio, 0.0, 1.0, false, path + "/damping_ratio");
  if (r.nullable_number(j, "breaking_strain", path, m.breaking_strain) && m.breaking_strain &&
      !(*m.breaking_strain > 0))
    r.fail(path + "/breaking_strain", "must be > 0 (or null: the line never breaks)");
  if (r.number(j, "slack", path, m.slack)) r.in_range(m.slack, -0.5, 0.9, false, path + "/slack");
  if (r.number(j, "friction", path, m.friction) && m.friction < 0) r.fail(path + "/friction", "must be >= 0");
  if (r.number(j, "drag_coefficient", path, m.drag_coefficient) && m.drag_coefficient < 0)
    r.fail(path + "/drag_coefficient", "must be >= 0");
  if (m.line_length > 0 && m.diameter > 0 && m.elements_per_line >= 3 &&
      m.line_length / (m.elements_per_line - 1) < m.diameter)
    r.fail(path + "/elements_per_line",
           "too many for the line: neighbouring elements would overlap (spacing " +
               fmt(m.line_length / (m.elements_per_line - 1)) + " m < diameter " + fmt(m.diameter) + " m)");
  s.mooring = m;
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
      r.fail("/shelter/position/" + std::to_string(a), "the hull's footprint lies outside the domain");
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
  if (!s.shelter && s.mooring) r.fail("/mooring", "a mooring needs a shelter (/shelter with \"support\": \"moored\")");
  if (!moored || !s.mooring) return;
  const auto& d = s.domain.box;
  const Mooring& m = *s.mooring;
  if (m.layout != "explicit" && s.shelter->elevation >= m.line_length * (1.0 - m.slack))
    r.fail("/mooring/line_length", "is too short to reach the ground from a keel " + fmt(s.shelter->elevation) +
                                       " m above it");
  const auto anchorages = mooring_anchorages(s);
  for (std::size_t i = 0; i < anchorages.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (anchorages[i].anchor[a] < d.min[a] || anchorages[i].anchor[a] > d.max[a]) {
        const std::string where = m.layout == "explicit" ? "/mooring/lines/" + std::to_string(i) + "/anchor/" +
                                                               std::to_string(a)
                                                         : "/mooring/line_length";
        r.fail(where, "puts the anchor of line " + std::to_string(i + 1) + " outside the domain (" +
                          std::string(1, kAxes[a]) + " = " + fmt(anchorages[i].anchor[a]) + ")");
        break;
      }
}

void read_time(JsonReader& r, const json& j, Scene& s) {
  const std::string path = "/time";
  if (!r.object(j, path, {"end", "output_every", "max_wall_s"})) return;
  if (r.number(j, "end", path, s.time.end)) r.positive(s.time.end, path + "/end");
  if (r.number(j, "output_every", path, s.time.output_every))
    r.positive(s.time.output_every, path + "/output_every");
  if (r.number(j, "max_wall_s", path, s.time.max_wall_s))
    r.positive(s.time.max_wall_s, path + "/max_wall_s");
}

void check_geometry(JsonReader& r, const Scene& s, const SceneLimits& limits) {
  const auto& d = s.domain.box;
  const double dp = s.resolution.dp;
  if (!(dp > 0)) return;
  double smallest = 1e300;
  for (int a = 0; a < 3; ++a) smallest = std::min(smallest, d.max[a] - d.min[a]);
  if (dp > smallest)
    r.fail("/resolution/dp", "is larger than the domain (" + fmt(dp) + " > smallest extent " +
                                 fmt(smallest) + ")");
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
      r.fail("/domain/periodic", std::string("periodic extent along ") + kAxes[a] +
                                     " must be at least 3 kernel supports (" + fmt(3 * cell) + " m)");
  if (!has_fluid(s) && !s.shelter)
    r.fail("/fluid/columns", "the scene has nothing to simulate: give a water column or a still water depth");
  const double n = estimate_particles(s);
  if (n > limits.max_particles)
    r.fail("/resolution/dp", "gives about " + fmt(std::round(n)) + " particles, over the cap of " +
                                 fmt(limits.max_particles) + "; use a coarser dp or a smaller domain");
}

json box_json(const Box& b) { return {{"min", b.min}, {"max", b.max}}; }

}  // namespace

Scene parse_scene(const json& doc, const SceneLimits& limits) {
  std::vector<InputProblem> problems;
  JsonReader r(problems);
  Scene s;
  if (!r.object(doc, "", {"name", "description", "domain", "fluid", "resolution", "obstacles",
                          "probes", "time", "output", "shelter", "mooring"}))
    throw InputError(problems);
  r.string(doc, "name", "", s.name);
  r.string(doc, "description", "", s.description);
  if (doc.contains("domain")) read_domain(r, doc["domain"], s);
  if (doc.contains("resolution")) read_resolution(r, doc["resolution"], s);
  if (doc.contains("fluid")) read_fluid(r, doc["fluid"], s);
  if (s.fluid.scheme == "isph") {
    // The Poisson solve runs in double; single precision is the wcsph pair loop's option.
    if (s.resolution.precision_given && s.resolution.precision == "single")
      r.fail("/resolution/precision",
             "the isph scheme runs in double (its Poisson solve needs it); set \"double\" or leave it out");
    s.resolution.precision = "double";
  }
  if (const json* obs = r.array(doc, "obstacles", "")) {
    for (std::size_t i = 0; i < obs->size(); ++i) {
      Box b;
      read_box(r, (*obs)[i], "/obstacles/" + std::to_string(i), b);
      s.obstacles.push_back(b);
    }
  }
  if (const json* probes = r.array(doc, "probes", "")) read_probes(r, *probes, s);
  if (doc.contains("time")) read_time(r, doc["time"], s);
  if (doc.contains("output")) {
    const json& o = doc["output"];
    if (r.object(o, "/output", {"vtk_every"}) && r.number(o, "vtk_every", "/output", s.output.vtk_every) &&
        s.output.vtk_every < 0)
      r.fail("/output/vtk_every", "must be >= 0 (0 = no snapshots)");
  }
  if (doc.contains("shelter")) read_shelter(r, doc["shelter"], s);
  if (doc.contains("mooring")) read_mooring(r, doc["mooring"], s);
  if (problems.empty()) check_shelter(r, s);
  // Issue 16: a free or moored hull under isph is coupled monolithically (its velocity is an
  // unknown of the Poisson solve, solver/effects/isph_body_rows.h); the explicit coupling it
  // replaced went unstable with a light hull (added mass), so no support kind is refused.
  if (problems.empty()) check_mooring(r, s);
  // A fixed or free shelter keeps a valid mooring section unused (so one study can compare
  // support kinds); it is not part of the resolved scene, whose hash is the unmoored one.
  if (problems.empty() && s.mooring && s.shelter->support != Support::Moored) s.mooring.reset();
  if (problems.empty()) check_geometry(r, s, limits);
  if (!problems.empty()) throw InputError(problems);
  s.hash = sha256_hex(scene_to_json(s).dump());
  return s;
}

json scene_to_json(const Scene& s) {
  auto faces = [](const std::vector<Face>& fs) {
    json a = json::array();
    for (const auto& f : fs) a.push_back(face_name(f));
    return a;
  };
  json periodic = json::array();
  for (int a = 0; a < 3; ++a)
    if (s.domain.periodic[a]) periodic.push_back(std::string(1, kAxes[a]));
  json columns = json::array();
  for (const auto& c : s.fluid.columns) {
    json cj = box_json(c);
    // Written only when set, so a scene of columns at rest keeps the hash it always had.
    if (c.velocity != Vec3d{0, 0, 0}) cj["velocity"] = c.velocity;
    columns.push_back(cj);
  }
  json obstacles = json::array();
  for (const auto& o : s.obstacles) obstacles.push_back(box_json(o));
  json probes = json::array();
  for (const auto& p : s.probes) {
    const char* kind = p.kind == ProbeKind::Elevation ? "elevation"
                       : p.kind == ProbeKind::Velocity ? "velocity"
                       : p.kind == ProbeKind::Bore     ? "bore"
                                                       : "pressure";
    json at = is_planar(p.kind) ? json{p.at[0], p.at[1]} : json(p.at);
    probes.push_back({{"name", p.name}, {"kind", kind}, {"at", at}});
  }
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json out = {
      {"name", s.name},
      {"description", s.description},
      {"domain",
       {{"min", s.domain.box.min},
        {"max", s.domain.box.max},
        {"walls", faces(s.domain.walls)},
        {"outflow", faces(s.domain.outflow)},
        {"periodic", periodic},
        {"wall_slip", s.domain.no_slip ? "no_slip" : "free"}}},
      {"fluid",
       {{"density", s.fluid.density},
        {"viscosity", s.fluid.viscosity},
        {"scheme", s.fluid.scheme},
        {"artificial_viscosity", s.fluid.artificial_viscosity},
        {"density_diffusion", s.fluid.density_diffusion},
        {"sound_speed", opt(s.fluid.sound_speed)},
        {"columns", columns},
        {"still_water_depth", opt(s.fluid.still_water_depth)},
        {"gravity", s.fluid.gravity}}},
      {"resolution",
       {{"dp", s.resolution.dp},
        {"dp_body", opt(s.resolution.dp_body)},
        {"h_over_dp", s.resolution.h_over_dp},
        {"cfl", s.resolution.cfl},
        {"precision", s.resolution.precision}}},
      {"obstacles", obstacles},
      {"probes", probes},
      {"time",
       {{"end", s.time.end}, {"output_every", s.time.output_every}, {"max_wall_s", s.time.max_wall_s}}},
      {"output", {{"vtk_every", s.output.vtk_every}}},
  };
  // The expert override is written only when set: scenes without it keep their hashes.
  if (s.resolution.fixed_dt) out["resolution"]["fixed_dt"] = *s.resolution.fixed_dt;
  // Shifting is written when it is on or the scheme is isph: wcsph scenes keep their hashes.
  if (s.fluid.shifting || s.fluid.scheme != "wcsph") out["fluid"]["shifting"] = s.fluid.shifting;
  if (s.shelter) {
    const Shelter& sh = *s.shelter;
    auto end = [](const HullEnd& e) { return json{{"length", e.length}, {"exponent", e.exponent}}; };
    out["shelter"] = {
        {"hull",
         {{"length", sh.hull.length},
          {"breadth", sh.hull.breadth},
          {"height", sh.hull.height},
          {"bow", end(sh.hull.bow)},
          {"stern", end(sh.hull.stern)},
          {"plan_rounding", sh.hull.plan_rounding}}},
        {"position", {sh.position[0], sh.position[1]}},
        {"elevation", sh.elevation},
        {"heading_deg", sh.heading_deg},
        {"mass", sh.mass},
        {"support", sh.support == Support::Fixed ? "fixed" : sh.support == Support::Free ? "free" : "moored"},
        {"friction", sh.friction},
        {"ground_contact",
         {{"modulus", sh.ground_contact.modulus},
          {"thickness", sh.ground_contact.thickness},
          {"damping_ratio", sh.ground_contact.damping_ratio}}},
        {"toe_distance", sh.toe_distance ? json(*sh.toe_distance) : json(nullptr)},
        {"applied_force", sh.applied_force}};
  }
  if (s.mooring) {
    const Mooring& m = *s.mooring;
    json lines = json::array();
    for (const auto& l : m.lines) lines.push_back({{"fairlead", l.fairlead}, {"anchor", l.anchor}});
    out["mooring"] = {{"layout", m.layout},
                      {"line_length", m.line_length},
                      {"stiffness", m.stiffness},
                      {"diameter", m.diameter},
                      {"material",
                       {{"young_modulus", m.material.young_modulus},
                        {"poisson_ratio", m.material.poisson_ratio},
                        {"density", m.material.density}}},
                      {"elements_per_line", m.elements_per_line},
                      {"damping_ratio", m.damping_ratio},
                      {"breaking_strain", opt(m.breaking_strain)},
                      {"slack", m.slack},
                      {"friction", m.friction},
                      {"drag_coefficient", m.drag_coefficient}};
    if (m.layout == "explicit") out["mooring"]["lines"] = lines;
  }
  return out;
}

json read_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError({{"", "cannot open file '" + file + "'"}});
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError({{"", "'" + file + "' is not valid JSON: " + e.what()}});
  }
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({{"", "override '" + text + "' must look like /path/to/field=value"}});
  Override o;
  o.pointer = text.substr(0, eq);
  if (o.pointer[0] != '/') o.pointer = "/" + o.pointer;
  const std::string value = text.substr(eq + 1);
  try {
    o.value = json::parse(value);
  } catch (const json::parse_error&) {
    o.value = value;
  }
  return o;
}

void apply_overrides(json& doc, const std::vector<Override>& overrides) {
  std::vector<InputProblem> problems;
  for (const auto& o : overrides) {
    try {
      json::json_pointer ptr(o.pointer);
      // The parent must exist (a missing section is created as an object).
      json::json_pointer parent = ptr.parent_pointer();
      if (!parent.empty() && !doc.contains(parent)) doc[parent] = json::object();
      if (!doc[parent].is_object() && !doc[parent].is_array()) {
        problems.push_back({o.pointer, "cannot set a field inside a " +
                                           std::string(doc[parent].type_name())});
        continue;
      }
      doc[ptr] = o.value;
    } catch (const json::exception& e) {
      problems.push_back({o.pointer, std::string("cannot apply override: ") + e.what()});
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

double estimate_particles(const Scene& s) {
  const double dp = s.resolution.dp;
  const auto& d = s.domain.box;
  double fluid = 0;
  for (const auto& c : s.fluid.columns)
    fluid += (c.max[0] - c.min[0]) * (c.max[1] - c.min[1]) * (c.max[2] - c.min[2]);
  if (s.fluid.still_water_depth)
    fluid += (d.max[0] - d.min[0]) * (d.max[1] - d.min[1]) * *s.fluid.still_water_depth;
  const double layers = std::ceil(2.0 * smoothing_length(s) / dp);
  double wall_area = 0;
  for (const auto& f : s.domain.walls) {
    const int a1 = (f.axis + 1) % 3, a2 = (f.axis + 2) % 3;
    wall_area += (d.max[a1] - d.min[a1] + 2 * layers * dp) * (d.max[a2] - d.min[a2] + 2 * layers * dp);
  }
  for (const auto& o : s.obstacles) {
    const double lx = o.max[0] - o.min[0], ly = o.max[1] - o.min[1], lz = o.max[2] - o.min[2];
    wall_area += 2 * (lx * ly + ly * lz + lx * lz);
  }
  double body = 0;
  if (s.shelter) {
    const double db = body_spacing(s);
    const Hull& h = s.shelter->hull;
    body = h.length * h.breadth * h.height / (db * db * db);  // at most the whole hull
  }
  return fluid / (dp * dp * dp) + wall_area * layers / (dp * dp) + body;
}

}  // namespace shelter
