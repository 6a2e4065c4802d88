#include "scene/scene_value_fields.h"

#include <cctype>
#include <map>
#include <utility>

#include "scene/scene_fields.h"

namespace shelter {

using nlohmann::json;

namespace {

/// Probes placed by (x, y) only: they sample the whole water column.
bool is_planar(ProbeKind k) {
  return k == ProbeKind::Elevation || k == ProbeKind::Bore;
}

const std::vector<std::pair<std::string, ProbeKind>> kProbeKinds = {
    {"elevation", ProbeKind::Elevation},
    {"velocity", ProbeKind::Velocity},
    {"pressure", ProbeKind::Pressure},
    {"bore", ProbeKind::Bore}};

bool parse_face(const std::string& s, Face& f) {
  if (s.size() != 2 || s[0] < 'x' || s[0] > 'z' || (s[1] != '-' && s[1] != '+')) return false;
  f.axis = s[0] - 'x';
  f.upper = s[1] == '+';
  return true;
}

/// One probe: a unique name of letters, digits and '_', a kind, and where it samples (x, y for
/// the planar kinds) inside the domain.
void read_probe(JsonReader& r, const json& j, const std::string& path, const Box& domain,
                std::map<std::string, std::size_t>& seen, std::size_t index, Probe& p) {
  std::string kind;
  r.string(j, "name", path, p.name);
  r.string(j, "kind", path, kind);
  if (p.name.empty()) r.fail(path + "/name", "is required (a non-empty name)");
  for (char c : p.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
      r.fail(path + "/name", "may hold only letters, digits and '_'");
      break;
    }
  if (p.name == "t" || p.name == "front_x")
    r.fail(path + "/name", "\"" + p.name + "\" is reserved");
  if (!p.name.empty() && seen.count(p.name))
    r.fail(path + "/name",
           "duplicate probe name (also /probes/" + std::to_string(seen[p.name]) + ")");
  seen[p.name] = index;
  bool known = false;
  for (const auto& [n, k] : kProbeKinds)
    if (n == kind) p.kind = k, known = true;
  if (!known) r.fail(path + "/kind", "must be one of elevation, velocity, pressure, bore");
  if (!j.contains("at")) {
    r.fail(path + "/at", "is required");
  } else if (is_planar(p.kind) && j["at"].is_array() && j["at"].size() == 2) {
    if (j["at"][0].is_number() && j["at"][1].is_number()) {
      p.at = {j["at"][0].get<double>(), j["at"][1].get<double>(), 0};
    } else {
      Vec3d ignored{0, 0, 0};
      r.vec(j["at"], path + "/at", 2, ignored);
    }
  } else {
    r.vec(j["at"], path + "/at", 3, p.at);
  }
  const int axes = is_planar(p.kind) ? 2 : 3;
  for (int a = 0; a < axes; ++a)
    if (p.at[a] < domain.min[a] || p.at[a] > domain.max[a])
      r.fail(path + "/at/" + std::to_string(a), "lies outside the domain");
}

json write_probe(const Probe& p) {
  std::string kind;
  for (const auto& [n, k] : kProbeKinds)
    if (k == p.kind) kind = n;
  const json at = is_planar(p.kind) ? json{p.at[0], p.at[1]} : json(p.at);
  return {{"name", p.name}, {"kind", kind}, {"at", at}};
}

}  // namespace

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
      r.fail(path + "/max/" + std::to_string(a),
             std::string("must be > min along ") + kAxisNames[a] + " (" + number_text(box.max[a]) +
                 " <= " + number_text(box.min[a]) + ")");
}

json write_box(const Box& b) {
  return {{"min", b.min}, {"max", b.max}};
}

void read_column(JsonReader& r, const json& j, const std::string& path, WaterColumn& c) {
  if (!r.object(j, path, {"min", "max", "velocity"})) return;
  json box = j;
  box.erase("velocity");
  read_box(r, box, path, c);
  if (j.contains("velocity")) r.vec(j["velocity"], path + "/velocity", 3, c.velocity);
}

json write_column(const WaterColumn& c) {
  json out = write_box(c);
  // Written only when set, so a column at rest hashes as a file without the key.
  if (c.velocity != Vec3d{0, 0, 0}) out["velocity"] = c.velocity;
  return out;
}

void read_line(JsonReader& r, const json& l, const std::string& lp, MooringLineSpec& spec) {
  if (!l.contains("fairlead"))
    r.fail(lp + "/fairlead", "is required (hull point, body frame)");
  else
    r.vec(l["fairlead"], lp + "/fairlead", 3, spec.fairlead);
  if (!l.contains("anchor"))
    r.fail(lp + "/anchor", "is required (world point)");
  else
    r.vec(l["anchor"], lp + "/anchor", 3, spec.anchor);
}

Field<Domain> faces(const std::string& key, std::vector<Face> Domain::*m) {
  return {key,
          [=](JsonReader& r, const json& j, const std::string& path, Domain& d) {
            if (!r.array(j, key, path)) return;
            auto& out = d.*m;
            out.clear();
            read_items(r, j, key, path, [&](const json& v, const std::string& p) {
              Face f;
              if (!v.is_string() || !parse_face(v.get<std::string>(), f)) {
                r.fail(p, "must be a face name: one of x-, x+, y-, y+, z-, z+");
                return;
              }
              for (const auto& g : out)
                if (g.axis == f.axis && g.upper == f.upper) r.fail(p, "face listed twice");
              out.push_back(f);
            });
          },
          [=](const Domain& d, json& out) {
            json a = json::array();
            for (const auto& f : d.*m) a.push_back(face_name(f));
            out[key] = a;
          }};
}

Field<Domain> periodic_axes() {
  return {"periodic",
          [](JsonReader& r, const json& j, const std::string& path, Domain& d) {
            read_items(r, j, "periodic", path, [&](const json& v, const std::string& p) {
              if (!v.is_string() || v.get<std::string>().size() != 1 ||
                  v.get<std::string>()[0] < 'x' || v.get<std::string>()[0] > 'z') {
                r.fail(p, "must be an axis name: x, y or z");
                return;
              }
              const int axis = v.get<std::string>()[0] - 'x';
              d.periodic[axis] = true;
              for (const auto& f : d.walls)
                if (f.axis == axis) r.fail(p, "a periodic axis cannot also have a wall face");
              for (const auto& f : d.outflow)
                if (f.axis == axis) r.fail(p, "a periodic axis cannot also have an outflow face");
              if (axis == 2) r.fail(p, "z cannot be periodic (gravity acts along z)");
            });
          },
          [](const Domain& d, json& out) {
            json a = json::array();
            for (int axis = 0; axis < 3; ++axis)
              if (d.periodic[axis]) a.push_back(std::string(1, kAxisNames[axis]));
            out["periodic"] = a;
          }};
}

Field<Scene> probes() {
  return {"probes",
          [](JsonReader& r, const json& j, const std::string&, Scene& s) {
            if (!r.array(j, "probes", "")) return;
            std::map<std::string, std::size_t> seen;
            std::size_t i = 0;
            read_items(r, j, "probes", "", [&](const json& v, const std::string& p) {
              const std::size_t index = i++;
              if (!r.object(v, p, {"name", "kind", "at"})) return;
              Probe probe;
              read_probe(r, v, p, s.domain.box, seen, index, probe);
              s.probes.push_back(probe);
            });
          },
          [](const Scene& s, json& out) {
            json a = json::array();
            for (const auto& p : s.probes) a.push_back(write_probe(p));
            out["probes"] = a;
          }};
}

}  // namespace shelter
