#include "study_service.h"

#include <chrono>
#include <cstdio>

#include "api_error.h"
#include "cost_estimate.h"
#include "scene/scene_json.h"

namespace shelter {

using nlohmann::json;

namespace {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

constexpr std::size_t kMaxCostProblems = 20;

}  // namespace

std::string study_status(JobPlace place, const TrialCounts& c) {
  if (place == JobPlace::Running) return "running";
  if (place == JobPlace::Waiting) return "queued";
  if (c.total > 0 && c.finished() == c.total) return "complete";
  if (c.cancelled > 0 && c.queued + c.running == 0) return "cancelled";
  return "interrupted";
}

StudyService::StudyService(const ServerConfig& config)
    : config_(config), gate_(config.db), presets_(config.scenes_dir) {
  queue_ = std::make_unique<JobQueue>(
      config_.workers, config_.max_queue, config_.threads_per_trial, config_.lease_s,
      [this](std::int64_t id, const JobControl& c) { run_job(id, c); },
      [this](std::int64_t id, JobEnd end) { job_done(id, end); });
  gate_.with([this](StudyStore& store) {
    for (const auto& s : store.studies()) {
      const StudyKind* kind = find_study_kind(s.kind);
      if (kind && kind->resume_at_start(store, s) && queue_->push(s.id, true)) ++resumed_;
    }
    return 0;
  });
}

StudyService::~StudyService() {
  stop(0);
}

void StudyService::run_job(std::int64_t id, const JobControl& control) {
  try {
    StudyStore store(config_.db);  // each worker writes through its own connection
    const auto study = store.study(id);
    const StudyKind* kind = study ? find_study_kind(study->kind) : nullptr;
    if (!kind) return;
    kind->run(store, id, control, presets_.loader());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study %lld: %s\n", static_cast<long long>(id), e.what());
  }
}

void StudyService::job_done(std::int64_t id, JobEnd end) {
  try {
    gate_.with([&](StudyStore& store) {
      if (end == JobEnd::Cancelled) return store.cancel_queued(id, "cancelled by request");
      if (end == JobEnd::Stopped) return store.requeue_stale(id, unix_now());
      return 0;
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study %lld: %s\n", static_cast<long long>(id), e.what());
  }
}

CostEstimate StudyService::check_cost(const StudyPlan& plan) const {
  CostEstimate worst;
  std::vector<InputProblem> problems;
  std::size_t over = 0;
  for (const auto& p : plan.points) {
    const CostEstimate e = estimate_cost(parse_scene(p.scene, SceneLimits{1e300}));
    if (e.cost > worst.cost) worst = e;
    if (e.cost <= config_.max_cost && e.particles <= config_.max_particles) continue;
    if (++over > kMaxCostProblems) continue;
    problems.push_back({p.params.empty() ? "/base_scene" : "/grid",
                        "trial " + std::to_string(p.number) + " " + p.params.dump() + ": about " +
                            fmt(e.particles) + " particles x " + fmt(e.steps) +
                            " steps = " + fmt(e.cost) + " particle-steps"});
  }
  if (over > kMaxCostProblems)
    problems.push_back({"", std::to_string(over - kMaxCostProblems) + " more trials over the cap"});
  if (!problems.empty())
    throw ApiError(422,
                   "estimated cost over this server's cap of " + fmt(config_.max_cost) +
                       " particle-steps (particles x time steps) or " + fmt(config_.max_particles) +
                       " particles per trial",
                   problems);
  return worst;
}

SubmitResult StudyService::submit(const std::string& body) {
  json doc;
  try {
    doc = json::parse(body);
  } catch (const json::parse_error& e) {
    throw ApiError(400, "the body is not a JSON study document", {{"", e.what()}});
  }
  const StudyKind& kind = study_kind_of(doc);
  const StudyPlan plan = kind.plan(doc, presets_.loader());
  const CostEstimate estimate = check_cost(plan);
  std::lock_guard lock(submit_mutex_);  // the queue's room cannot change between check and push
  if (queue_->full())
    throw ApiError(429, "the job queue is full (" + std::to_string(queue_->waiting()) +
                            " studies waiting); try again later");
  SubmitResult r;
  r.estimate = estimate;
  bool needs_run = false;
  const TrialCounts c = gate_.with([&](StudyStore& store) {
    r.id = plan.create(store, r.created);
    needs_run = kind.needs_run(store, *store.study(r.id));
    return store.counts(r.id);
  });
  if (needs_run) queue_->push(r.id);
  r.status = study_status(queue_->place(r.id), c);
  return r;
}

std::string StudyService::cancel(std::int64_t id) {
  const auto c = gate_.with([&](StudyStore& store) -> std::optional<TrialCounts> {
    if (!store.study(id)) return std::nullopt;
    return store.counts(id);
  });
  if (!c) throw ApiError(404, "no study " + std::to_string(id));
  const JobPlace was = queue_->cancel(id);
  if (was == JobPlace::Running) return "cancelling";
  if (was == JobPlace::None && c->queued + c->running == 0)
    throw ApiError(409, "study " + std::to_string(id) + " is " + study_status(was, *c) +
                            "; there is nothing to cancel");
  gate_.with([&](StudyStore& store) { return store.cancel_queued(id, "cancelled by request"); });
  return "cancelled";
}

std::string StudyService::status(std::int64_t id, const TrialCounts& counts) const {
  return study_status(queue_->place(id), counts);
}

void StudyService::stop(double grace_s) {
  if (queue_) queue_->stop(grace_s);
}

}  // namespace shelter
