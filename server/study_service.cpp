#include "study_service.h"

#include <chrono>
#include <cstdio>

#include "api_error.h"
#include "cost/scene_cost.h"
#include "scene/scene_json.h"
#include "search/simulation_evaluator.h"
#include "study/scene_resolution.h"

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

std::string study_status(const StudyRecord& s, const TrialCounts& c) {
  if (s.status) return state_name(*s.status);
  if (c.total > 0 && c.finished() == c.total) return state_name(StudyState::Complete);
  if (c.cancelled > 0 && c.queued + c.running == 0) return state_name(StudyState::Cancelled);
  return "interrupted";
}

StudyService::StudyService(const ServerConfig& config)
    : config_(config), writer_(config.db), presets_(config.scenes_dir) {
  if (config_.remote_slots > 0) http_workers_ = std::make_unique<HttpWorkers>(config_.lease);
  queue_ = std::make_unique<JobQueue>(
      config_.workers, config_.max_queue, config_.threads_per_trial, config_.lease,
      [this](std::int64_t id, const JobControl& c) { run_job(id, c); },
      [this](std::int64_t id, JobEnd end) { job_done(id, end); });
  writer_.with([this](StudyStore& store) {
    for (const auto& s : store.studies()) {
      const StudyKind* kind = find_study_kind(s.kind);
      if (!kind || !kind->resume_at_start(store, s)) continue;
      store.set_study_status(s.id, StudyState::Queued, "resumed at the server's start");
      if (queue_->push(s.id, true)) ++resumed_;
    }
    model_ = CostModel(stored_cost_samples(store));
    return 0;
  });
}

double StudyService::predicted_remaining_s(StudyStore& store, std::int64_t id) const {
  constexpr std::size_t kSampled = 50;  // unfinished trials predicted; the rest take their mean
  const CostModel model = cost_model();
  const auto scenes = store.trial_scenes(id);
  double sum = 0;
  std::size_t predicted = 0, unfinished = 0;
  for (const auto& t : store.trials(id, false)) {
    if (t.status != TrialState::Queued && t.status != TrialState::Running) continue;
    ++unfinished;
    if (predicted >= kSampled) continue;
    const auto it = scenes.find(t.id);
    if (it == scenes.end()) continue;
    try {
      sum += model.predict(stored_scene(it->second), config_.threads_per_trial)
                 .seconds;
      ++predicted;
    } catch (const InputError&) {
    }
  }
  return predicted > 0 ? sum / predicted * unfinished : 0;
}

StudyService::~StudyService() {
  stop(0);
}

void StudyService::run_job(std::int64_t id, const JobControl& control) {
  try {
    const auto study = writer_.with([&](StudyStore& store) { return store.study(id); });
    const StudyKind* kind = study ? find_study_kind(study->kind) : nullptr;
    if (!kind) return;
    JobControl c = control;
    c.wrap_evaluator = config_.wrap_evaluator;
    c.remote = http_workers_.get();
    c.remote_slots = config_.remote_slots;
    kind->run(writer_, id, c, presets_.loader());
  } catch (const StudyHeldError& e) {  // another process runs it; its status is that one's
    std::fprintf(stderr, "study %lld: %s\n", static_cast<long long>(id), e.what());
  } catch (const StudyFailedError& e) {  // the runner stored it; a retry may have followed
    std::fprintf(stderr, "study %lld failed: %s\n", static_cast<long long>(id), e.what());
  } catch (const std::exception& e) {
    // Errors are data: what throws before a runner starts ends the study failed with the
    // message, and it waits for a retry.
    std::fprintf(stderr, "study %lld failed: %s\n", static_cast<long long>(id), e.what());
    try {
      writer_.with([&](StudyStore& store) {
        store.set_study_status(id, StudyState::Failed, e.what());
        return 0;
      });
    } catch (const std::exception& again) {
      std::fprintf(stderr, "study %lld: %s\n", static_cast<long long>(id), again.what());
    }
  }
}

void StudyService::job_done(std::int64_t id, JobEnd end) {
  try {
    writer_.with([&](StudyStore& store) {
      const auto s = store.study(id);
      if (!s || s->status == StudyState::Failed || end == JobEnd::Finished) return 0;
      if (end == JobEnd::Cancelled) {
        store.cancel_queued(id, "cancelled by request");
        if (s->status != StudyState::Complete)
          store.set_study_status(id, StudyState::Cancelled, "cancelled by request");
        return 0;
      }
      store.requeue_stale(id, unix_now());  // stopped: resumes at the next start
      if (s->status != StudyState::Complete)
        store.set_study_status(id, StudyState::Queued,
                               "stopped by a server shutdown; resumes at the next start");
      return 0;
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study %lld: %s\n", static_cast<long long>(id), e.what());
  }
}

nlohmann::json estimate_json(const CostEstimate& e, const StudyTime& predicted) {
  json out = {{"particles", e.particles},
              {"steps", e.steps},
              {"cost", e.cost},
              {"scene_hash", e.scene_hash}};
  out.update(prediction_json(predicted));
  return out;
}

StudyTime StudyService::predict(const StudyPlan& plan, const CostModel& model) {
  // Sweeps and optimisations run one trial at a time on this process, or one a remote slot.
  const int jobs = config_.remote_slots > 0 ? config_.remote_slots : 1;
  return writer_.with(
      [&](StudyStore& store) { return plan.predict(store, model, config_.threads_per_trial, jobs); });
}

CostEstimate StudyService::check_cost(const StudyPlan& plan, const CostModel& model,
                                      const StudyTime& predicted) const {
  CostEstimate worst;
  std::vector<InputProblem> problems;
  std::size_t over = 0;
  for (const auto& p : plan.points) {
    // the scene resolve_scene made: the one that runs
    const CostPrediction c = model.predict(p.parsed, config_.threads_per_trial);
    CostEstimate e = c.size;
    e.scene_hash = p.scene_hash;
    if (e.cost > worst.cost) worst = e;
    const bool too_long = config_.max_seconds > 0 && c.seconds > config_.max_seconds;
    if (e.cost <= config_.max_cost && e.particles <= config_.max_particles && !too_long) continue;
    if (++over > kMaxCostProblems) continue;
    problems.push_back({p.params.empty() ? "/base_scene" : "/grid",
                        "trial " + std::to_string(p.number) + " " + p.params.dump() + ": about " +
                            fmt(e.particles) + " particles x " + fmt(e.steps) + " steps = " +
                            fmt(e.cost) + " particle-steps, predicted " + fmt(c.seconds) + " s"});
  }
  if (over > kMaxCostProblems)
    problems.push_back({"", std::to_string(over - kMaxCostProblems) + " more trials over the cap"});
  if (!problems.empty()) {
    std::string caps = fmt(config_.max_cost) + " particle-steps (particles x time steps) or " +
                       fmt(config_.max_particles) + " particles";
    if (config_.max_seconds > 0) caps += " or " + fmt(config_.max_seconds) + " s predicted";
    throw ApiError(422, "estimated cost over this server's cap of " + caps + " per trial", problems)
        .with({{"estimate", estimate_json(worst, predicted)}});
  }
  return worst;
}

StudyPlan StudyService::checked_plan(const std::string& body, CostEstimate& estimate,
                                     StudyTime& predicted) {
  json doc;
  try {
    doc = json::parse(body);
  } catch (const json::parse_error& e) {
    throw ApiError(400, "the body is not a JSON study document", {{"", e.what()}});
  }
  const StudyKind& kind = study_kind_of(doc);
  StudyPlan plan = kind.plan(doc, presets_.loader());
  // the rate of this machine: fitted to the runs the store holds (the built-in one when none)
  const CostModel model =
      writer_.with([](StudyStore& store) { return CostModel(stored_cost_samples(store)); });
  {
    std::lock_guard lock(model_mutex_);
    model_ = model;
  }
  predicted = predict(plan, model);
  estimate = check_cost(plan, model, predicted);
  return plan;
}

SubmitResult StudyService::estimate(const std::string& body) {
  SubmitResult r;
  checked_plan(body, r.estimate, r.predicted);
  r.status = "estimate";
  return r;
}

SubmitResult StudyService::submit(const std::string& body) {
  CostEstimate estimate;
  StudyTime predicted;
  const StudyPlan plan = checked_plan(body, estimate, predicted);
  const StudyKind& kind = study_kind_of(json::parse(body));
  std::lock_guard lock(submit_mutex_);  // the queue's room cannot change between check and push
  if (queue_->full())
    throw ApiError(429, "the job queue is full (" + std::to_string(queue_->waiting()) +
                            " studies waiting); try again later");
  SubmitResult r;
  r.estimate = estimate;
  r.predicted = predicted;
  bool needs_run = false;
  writer_.with([&](StudyStore& store) {
    r.id = plan.create(store, r.created);
    needs_run = kind.needs_run(store, *store.study(r.id));
    if (needs_run && queue_->place(r.id) == JobPlace::None)
      store.set_study_status(r.id, StudyState::Queued, "");
    return 0;
  });
  if (needs_run) queue_->push(r.id);
  r.status = writer_.with(
      [&](StudyStore& store) { return study_status(*store.study(r.id), store.counts(r.id)); });
  return r;
}

std::string StudyService::cancel(std::int64_t id) {
  const auto found = writer_.with([&](StudyStore& store) {
    const auto s = store.study(id);
    return s ? std::optional(std::pair(*s, store.counts(id))) : std::nullopt;
  });
  if (!found) throw ApiError(404, "no study " + std::to_string(id));
  const auto& [study, c] = *found;
  const JobPlace was = queue_->cancel(id);
  if (was == JobPlace::Running) return "cancelling";
  if (was == JobPlace::None && c.queued + c.running == 0 && study.status != StudyState::Queued)
    throw ApiError(409, "study " + std::to_string(id) + " is " + study_status(study, c) +
                            "; there is nothing to cancel");
  writer_.with([&](StudyStore& store) {
    store.cancel_queued(id, "cancelled by request");
    store.set_study_status(id, StudyState::Cancelled, "cancelled by request");
    return 0;
  });
  return state_name(StudyState::Cancelled);
}

std::string StudyService::retry(std::int64_t id) {
  const auto study = writer_.with([&](StudyStore& store) { return store.study(id); });
  if (!study) throw ApiError(404, "no study " + std::to_string(id));
  if (study->status != StudyState::Failed)
    throw ApiError(409, "study " + std::to_string(id) + " is " +
                            (study->status ? state_name(*study->status) : "not failed") +
                            "; only a failed study can be retried");
  std::lock_guard lock(submit_mutex_);
  if (queue_->full())
    throw ApiError(429, "the job queue is full (" + std::to_string(queue_->waiting()) +
                            " studies waiting); try again later");
  writer_.with([&](StudyStore& store) {
    store.requeue_stale(id, unix_now());
    store.set_study_status(id, StudyState::Queued, "retry requested after: " + study->status_text);
    return 0;
  });
  queue_->push_again(id);  // the failed run may still be winding down: queued after it ends
  return state_name(StudyState::Queued);
}

void StudyService::stop(double grace_s) {
  if (queue_) queue_->stop(grace_s);
}

}  // namespace shelter
