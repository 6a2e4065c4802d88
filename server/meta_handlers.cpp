// GET /api/health and GET /api/presets.
#include "api_error.h"
#include "api_handlers.h"
#include "cost/scene_cost.h"
#include "optimizer_versions.h"
#include "scene/scene_json.h"
#include "server_versions.h"
#include "study/scene_resolution.h"

namespace shelter {

using nlohmann::json;

void get_health(StudyService& s, const httplib::Request&, httplib::Response& res) {
  const JobQueue& q = s.queue();
  json remote = nullptr;
  if (HttpWorkers* w = s.http_workers()) {
    const auto [polling, running] = w->load();
    remote = {{"slots", s.config().remote_slots}, {"polling", polling}, {"running", running}};
  }
  reply_json(res, 200,
             {{"status", "ok"},
              {"remote_workers", remote},
              {"version", SHELTER_SERVER_VERSION},
              {"libraries", optimizer_library_versions() + ", " + server_library_version()},
              {"queue_length", q.waiting()},
              {"max_queue", s.config().max_queue},
              {"workers", q.workers()},
              {"workers_busy", q.busy()},
              {"token_required", !s.config().token.empty()},
              {"max_cost", s.config().max_cost}});
}

void get_presets(StudyService& s, const httplib::Request&, httplib::Response& res) {
  json out = json::array();
  for (const auto& name : s.presets().names()) {
    json p = {{"name", name}};
    try {
      const Scene scene = stored_scene(s.presets().load(name));
      const CostEstimate e = estimate_cost(scene);
      p["description"] = scene.description;
      p["end_time"] = scene.time.end;
      p["dp"] = scene.resolution.dp;
      p["particles"] = e.particles;
      p["dt"] = e.dt;
      p["steps"] = e.steps;
      p["cost"] = e.cost;
      p["within_cap"] = e.cost <= s.config().max_cost;
    } catch (const InputError& e) {
      p["error"] = e.what();
    }
    out.push_back(p);
  }
  reply_json(res, 200, {{"presets", out}, {"max_cost", s.config().max_cost}});
}

}  // namespace shelter
