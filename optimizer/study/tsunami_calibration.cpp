#include "study/tsunami_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "scene/design_tsunami.h"
#include "scene/scene_error.h"
#include "scene/scene_json.h"

namespace shelter {

namespace {

/// Bumped when the search changes what it would answer for a stored key.
constexpr const char* kCalibrationVersion = "tsunami-calibration-1";

nlohmann::json without_column(nlohmann::json doc) {
  if (doc.contains("tsunami") && doc["tsunami"].is_object()) doc["tsunami"].erase("column");
  return doc;
}

/// The scene's lattice as the calibration moves on it: a column of `n` layers and `m` particle
/// columns from the domain's upstream end, inside the channel's bounds.
struct ColumnLattice {
  double dp = 0, x0 = 0, z0 = 0, column_z = 0;
  int n_lo = 0, n_hi = 0, m_lo = 0, m_hi = 0;
  double x_toe = 0;

  RitterColumn column(int n, int m) const { return {z0 + n * dp - column_z, x0 + m * dp}; }
  int layers(double height) const {
    return static_cast<int>(std::lround((column_z + height - z0) / dp));
  }
  int gate(double x) const { return static_cast<int>(std::lround((x - x0) / dp)); }
};

ColumnLattice lattice_of(const Scene& s) {
  ColumnLattice l;
  const WaterColumn& c = s.fluid.columns.front();
  const Box& d = s.domain.box;
  l.dp = s.resolution.dp;
  l.x0 = d.min[0];
  l.z0 = d.min[2];
  l.column_z = c.min[2];
  l.n_lo = static_cast<int>(std::floor((c.min[2] - d.min[2]) / l.dp + 1e-9)) + 2;
  l.n_hi = static_cast<int>(std::floor((d.max[2] - d.min[2]) / l.dp + 1e-9));
  l.m_lo = static_cast<int>(std::ceil((c.min[0] - d.min[0]) / l.dp - 1e-9)) + 2;
  const double edge = s.shelter ? s.shelter->position[0] - 0.5 * s.shelter->hull.length : d.max[0];
  l.m_hi = static_cast<int>(std::ceil((edge - d.min[0]) / l.dp - 1e-9)) - 2;
  for (const auto& p : s.probes)
    if (p.name == "toe") l.x_toe = p.at[0];
  return l;
}

double metric_or_nan(const RunResult& r, const char* name) {
  const auto it = r.metrics.find(name);
  return it == r.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

/// The stored key of a first-guess scene's hash under `terms`.
std::string key_of(const std::string& first_guess_hash, const CalibrationTerms& terms) {
  return sha256_hex(std::string(kCalibrationVersion) + " tolerance " +
                    std::to_string(terms.tolerance) + " runs " + std::to_string(terms.max_runs) +
                    " " + first_guess_hash);
}

}  // namespace

double CalibrationRun::worst_error(double h2_target, double u2_target) const {
  if (status != "ok" || !(h2 > 0) || !(u2 > 0)) return std::numeric_limits<double>::infinity();
  return std::max(std::abs(h2 / h2_target - 1), std::abs(u2 / u2_target - 1));
}

const CalibrationRun& TsunamiCalibration::closest() const {
  if (best < 0 || best >= static_cast<int>(runs.size()))
    throw std::logic_error("the calibration has no run that ended ok");
  return runs[static_cast<std::size_t>(best)];
}

std::string calibration_key(const nlohmann::json& scene_doc, const CalibrationTerms& terms) {
  return key_of(parse_scene(without_column(scene_doc)).hash, terms);
}

TsunamiCalibration calibrate_tsunami(const nlohmann::json& scene_doc, const BoreRunner& run,
                                     const CalibrationTerms& terms) {
  const nlohmann::json base = without_column(scene_doc);
  const Scene first = parse_scene(base);
  if (!first.tsunami || !first.scale)
    throw InputError(
        std::vector<InputProblem>{{"/tsunami", "the scene names no design tsunami to calibrate"}});
  const ModelBore target = model_bore(*first.tsunami, *first.scale, first.fluid.gravity);
  const ColumnLattice lat = lattice_of(first);
  const double g = first.fluid.gravity;

  TsunamiCalibration cal;
  cal.key = key_of(first.hash, terms);
  cal.h2_target = target.h2;
  cal.u2_target = target.u2;
  cal.tolerance = terms.tolerance;

  const WaterColumn& c0 = first.fluid.columns.front();
  int n = std::clamp(lat.layers(c0.max[2] - c0.min[2]), lat.n_lo, lat.n_hi);
  int m = std::clamp(lat.gate(c0.max[0]), lat.m_lo, lat.m_hi);
  std::set<std::pair<int, int>> ran;
  std::string bound;  // the channel's bound the last Ritter column lay beyond, if any
  while (static_cast<int>(cal.runs.size()) < terms.max_runs) {
    ran.insert({n, m});
    const RitterColumn col = lat.column(n, m);
    nlohmann::json doc = base;
    doc["tsunami"]["column"] = {{"height_m", col.h0}, {"gate_x_m", col.gate_x}};
    const RunResult r = run(parse_scene(doc));
    CalibrationRun cr;
    cr.height_m = col.h0;
    cr.gate_x_m = col.gate_x;
    cr.status = status_name(r.status);
    cr.reason = r.reason;
    cr.h2 = metric_or_nan(r, "h2");
    cr.u2 = metric_or_nan(r, "u2");
    cr.window_s = metric_or_nan(r, "impact_start_s") - 0.5 * kBoreWindowS;
    cr.wall_s = r.wall_s;
    cal.runs.push_back(cr);
    const double err = cr.worst_error(target.h2, target.u2);
    if (cal.best < 0 ||
        err < cal.runs[static_cast<std::size_t>(cal.best)].worst_error(target.h2, target.u2))
      if (std::isfinite(err)) cal.best = static_cast<int>(cal.runs.size()) - 1;
    if (!std::isfinite(err)) {
      char gate[64];
      std::snprintf(gate, sizeof gate, "%.4g", cr.gate_x_m);
      cal.note = cr.status == "ok" ? "the column with its gate at x = " + std::string(gate) +
                                         " m made no bore at the toe gauge"
                                   : "a calibration run ended " + cr.status +
                                         (cr.reason.empty() ? std::string() : ": " + cr.reason);
      break;
    }
    if (err <= terms.tolerance) {
      cal.note = "the toe gauge read the target within " +
                 std::to_string(static_cast<int>(std::lround(100 * terms.tolerance))) + "%";
      break;
    }
    // Ritter's flow for this column at the run's window, and the run's ratios to it.
    const double t_w = std::max(cr.window_s, 1e-3);
    const auto ritter = ritter_flow(col, lat.x_toe, t_w, g);
    const double a_h = cr.h2 / ritter[0], a_u = cr.u2 / std::max(ritter[1], 1e-9);
    const RitterColumn next = ritter_column(target.h2 / a_h, target.u2 / a_u, lat.x_toe, t_w, g);
    const double n_star = (lat.column_z + next.h0 - lat.z0) / lat.dp;
    const double m_star = (next.gate_x - lat.x0) / lat.dp;
    bound.clear();
    if (n_star > lat.n_hi + 0.5) bound = "a column taller than the domain";
    if (m_star < lat.m_lo - 0.5) bound = "a gate upstream of the column's upstream face";
    if (m_star > lat.m_hi + 0.5) bound = "a gate at the hull";
    double best_pred = std::numeric_limits<double>::infinity();
    bool found = false;
    for (const int cn : {static_cast<int>(std::floor(n_star)), static_cast<int>(std::ceil(n_star))})
      for (const int cm :
           {static_cast<int>(std::floor(m_star)), static_cast<int>(std::ceil(m_star))}) {
        const int kn = std::clamp(cn, lat.n_lo, lat.n_hi), km = std::clamp(cm, lat.m_lo, lat.m_hi);
        if (ran.count({kn, km})) continue;
        const auto p = ritter_flow(lat.column(kn, km), lat.x_toe, t_w, g);
        const double pred =
            std::max(std::abs(a_h * p[0] / target.h2 - 1), std::abs(a_u * p[1] / target.u2 - 1));
        if (pred < best_pred) {
          best_pred = pred;
          n = kn;
          m = km;
          found = true;
        }
      }
    if (!found) {
      cal.note = "the next column on the lattice has already run";
      break;
    }
  }
  if (cal.note.empty()) cal.note = "stopped after " + std::to_string(terms.max_runs) + " runs";
  if (cal.best >= 0)
    cal.reached = cal.closest().worst_error(target.h2, target.u2) <= terms.tolerance;
  if (!cal.reached && !bound.empty())
    cal.note += "; the target asks for " + bound + ": the channel cannot make it";
  return cal;
}

nlohmann::json calibrated_scene(const nlohmann::json& scene_doc, const TsunamiCalibration& c) {
  nlohmann::json doc = scene_doc;
  const CalibrationRun& r = c.closest();
  doc["tsunami"]["column"] = {{"height_m", r.height_m}, {"gate_x_m", r.gate_x_m}};
  return doc;
}

nlohmann::json calibration_to_json(const TsunamiCalibration& c) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : c.runs)
    runs.push_back({{"height_m", r.height_m},
                    {"gate_x_m", r.gate_x_m},
                    {"status", r.status},
                    {"reason", r.reason},
                    {"h2", r.h2},
                    {"u2", r.u2},
                    {"h2_error", r.h2 / c.h2_target - 1},
                    {"u2_error", r.u2 / c.u2_target - 1},
                    {"window_s", r.window_s},
                    {"wall_s", r.wall_s}});
  return {{"key", c.key},
          {"h2_target", c.h2_target},
          {"u2_target", c.u2_target},
          {"tolerance", c.tolerance},
          {"runs", runs},
          {"best", c.best},
          {"reached", c.reached},
          {"note", c.note}};
}

TsunamiCalibration calibration_from_json(const nlohmann::json& j) {
  TsunamiCalibration c;
  c.key = j.at("key").get<std::string>();
  c.h2_target = j.at("h2_target").get<double>();
  c.u2_target = j.at("u2_target").get<double>();
  c.tolerance = j.at("tolerance").get<double>();
  for (const auto& r : j.at("runs")) {
    CalibrationRun cr;
    cr.height_m = r.at("height_m").get<double>();
    cr.gate_x_m = r.at("gate_x_m").get<double>();
    cr.status = r.at("status").get<std::string>();
    cr.reason = r.at("reason").get<std::string>();
    // A NaN is written as null: a run that read no bore.
    cr.h2 = r.at("h2").is_null() ? std::nan("") : r.at("h2").get<double>();
    cr.u2 = r.at("u2").is_null() ? std::nan("") : r.at("u2").get<double>();
    cr.window_s = r.at("window_s").is_null() ? std::nan("") : r.at("window_s").get<double>();
    cr.wall_s = r.at("wall_s").get<double>();
    c.runs.push_back(cr);
  }
  c.best = j.at("best").get<int>();
  c.reached = j.at("reached").get<bool>();
  c.note = j.at("note").get<std::string>();
  return c;
}

}  // namespace shelter
