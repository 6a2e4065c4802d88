#include "io/run_output.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "scene/scene_json.h"

namespace shelter {

using nlohmann::json;

std::string status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Unstable: return "unstable";
    case RunStatus::Timeout: return "timeout";
    case RunStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

json summary_json(const RunResult& r, const Scene& scene) {
  json ran = json::array();
  for (const auto& e : r.effects_ran) {
    json item = {{"name", e.name}, {"seconds", e.seconds}, {"share", e.share}};
    if (!e.fused_into.empty()) item["fused_into"] = e.fused_into;
    ran.push_back(item);
  }
  json skipped = json::array();
  for (const auto& e : r.effects_skipped) skipped.push_back({{"name", e.name}, {"reason", e.reason}});
  json metrics = json::object();
  for (const auto& [k, v] : r.metrics) metrics[k] = v;
  const auto& p = r.particles;
  json out = {
      {"schema", kSummarySchema},
      {"scene_name", scene.name},
      {"scene_hash", r.scene_hash},
      {"status", status_name(r.status)},
      {"reason", r.reason.empty() ? json(nullptr) : json(r.reason)},
      {"effects", {{"ran", ran}, {"skipped", skipped}}},
      {"particles",
       {{"fluid", p.fluid},
        {"wall", p.wall},
        {"body", p.body},
        {"mooring", p.mooring},
        {"removed_by_outflow", p.removed_by_outflow},
        {"left_domain", p.left_domain},
        {"leaked", p.leaked},
        {"fluid_final", p.fluid_final},
        {"wall_contact_corrections", p.wall_contact_corrections}}},
      {"mass",
       {{"fluid_initial_kg", p.fluid * r.fluid_particle_mass},
        {"fluid_final_kg", p.fluid_final * r.fluid_particle_mass},
        {"removed_by_outflow_kg", p.removed_by_outflow * r.fluid_particle_mass},
        {"left_domain_kg", p.left_domain * r.fluid_particle_mass}}},
      {"steps", r.steps},
      {"sim_time", r.sim_time},
      {"wall_s", r.wall_s},
      {"threads", r.threads},
      {"numerics",
       {{"sound_speed", r.sound_speed},
        {"smoothing_length", r.smoothing_length},
        {"dt_min", r.dt_min},
        {"dt_max", r.dt_max},
        {"bytes_per_particle", r.bytes_per_particle},
        {"pair_loop", r.pair_loop}}},
      {"metrics", metrics},
  };
  for (const auto& [key, value] : r.numerics) out["numerics"][key] = value;
  if (r.instability)
    out["instability"] = {{"step", r.instability->step}, {"time", r.instability->time},
                          {"reason", r.instability->reason}};
  return out;
}

std::string series_csv(const RunResult& r) {
  std::ostringstream out;
  out.precision(10);
  for (std::size_t c = 0; c < r.series_names.size(); ++c) out << (c ? "," : "") << r.series_names[c];
  out << "\n";
  for (const auto& row : r.series) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << row[c];
    out << "\n";
  }
  return out.str();
}

void write_file_atomic(const std::string& file, const std::string& text) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + tmp);
  }
  std::filesystem::rename(tmp, file);
}

void write_run_outputs(const std::string& dir, const RunResult& r, const Scene& scene) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/scene.json", scene_to_json(scene).dump(2) + "\n");
  write_file_atomic(dir + "/series.csv", series_csv(r));
  // The summary goes last: its presence means the run's outputs are complete.
  write_file_atomic(dir + "/summary.json", summary_json(r, scene).dump(2) + "\n");
}

}  // namespace shelter
