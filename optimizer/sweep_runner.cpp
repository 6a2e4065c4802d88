#include "sweep_runner.h"

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "io/run_output.h"
#include "lease_owner.h"
#include "run/simulation.h"
#include "scene/scene_json.h"

namespace shelter {

namespace {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

SweepEvent event(SweepEvent::Kind kind, const std::optional<ClaimedTrial>& trial,
                 const std::optional<TrialOutcome>& outcome) {
  SweepEvent e;
  e.kind = kind;
  e.trial = trial;
  e.outcome = outcome;
  return e;
}

/// The coordinator: owns the store connection; workers reach it only through `mutex`.
struct Coordinator {
  Coordinator(StudyStore& s, std::int64_t id, const SweepOptions& o)
      : store(s), study_id(id), options(o) {}
  StudyStore& store;
  std::int64_t study_id;
  const SweepOptions& options;
  std::string owner = this_lease_owner();
  std::mutex mutex;
  int computed = 0, cache_hits = 0;
  std::atomic<int> active{0};
  std::string error;  // first store error of a worker
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  bool cancelled() const { return options.cancel && options.cancel->load(); }
  bool draining() const { return options.drain && options.drain->load(); }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  void emit(SweepEvent e) {  // caller holds the mutex
    if (!options.on_event) return;
    e.counts = store.counts(study_id);
    e.computed = computed;
    e.cache_hits = cache_hits;
    e.elapsed_s = elapsed();
    options.on_event(e);
  }
};

void work(Coordinator& c) {
  for (;;) {
    std::optional<ClaimedTrial> trial;
    {
      std::lock_guard lock(c.mutex);
      if (c.cancelled() || c.draining()) return;
      trial = c.store.claim(c.study_id, c.owner, unix_now(), c.options.lease_s);
      if (trial && trial->cached) {
        ++c.cache_hits;
        c.emit(event(SweepEvent::Kind::TrialFinished, trial, std::nullopt));
        continue;
      }
      if (!trial && c.store.counts(c.study_id).queued == 0) return;
    }
    if (!trial) {  // queued trials wait for a running trial of the same scene
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    bool cancelled = false;
    TrialOutcome outcome =
        trial_outcome(trial->scene, c.options.threads_per_job, c.options.cancel, cancelled);
    std::lock_guard lock(c.mutex);
    if (cancelled) {
      c.store.release(trial->id, c.owner, "cancelled", "sweep interrupted");
      return;
    }
    if (c.store.finish(trial->id, c.owner, outcome, unix_now())) {
      ++c.computed;
      c.emit(event(SweepEvent::Kind::TrialFinished, trial, outcome));
    }
  }
}

void worker(Coordinator& c) {
  try {
    work(c);
  } catch (const std::exception& e) {
    std::lock_guard lock(c.mutex);
    if (c.error.empty()) c.error = e.what();
  }
  --c.active;
}

}  // namespace

TrialOutcome outcome_from_result(const RunResult& r, const Scene& scene) {
  TrialOutcome o;
  o.wall_s = r.wall_s;
  switch (r.status) {
    case RunStatus::Ok:
      o.status = "complete";
      break;
    case RunStatus::Unstable:
      o.status = "unstable";
      break;
    case RunStatus::Timeout:
      o.status = "failed";
      break;
    case RunStatus::Cancelled:
      o.status = "cancelled";
      break;
  }
  o.reason = r.status == RunStatus::Timeout ? "timeout: " + r.reason : r.reason;
  o.metrics = r.metrics;
  o.series_names = r.series_names;
  o.series = r.series;
  o.summary_json = summary_json(r, scene).dump();
  return o;
}

TrialOutcome trial_outcome(const nlohmann::json& scene_doc, int threads,
                           const std::atomic<bool>* cancel, bool& cancelled) {
  TrialOutcome o;
  cancelled = false;
  try {
    const Scene scene = parse_scene(scene_doc, SceneLimits{1e300});
    RunOptions opt;
    opt.threads = threads;
    opt.cancel = cancel;
    const RunResult r = run_scene(scene, opt);
    cancelled = r.status == RunStatus::Cancelled;
    o = outcome_from_result(r, scene);
  } catch (const InputError& e) {
    o.status = "failed";
    o.reason = "invalid scene: " + std::string(e.what());
  } catch (const std::exception& e) {
    o.status = "failed";
    o.reason = e.what();
  }
  return o;
}

SweepReport run_sweep(StudyStore& store, std::int64_t study_id, const SweepOptions& options) {
  Coordinator c(store, study_id, options);
  SweepReport report;
  {
    const TrialCounts before = store.counts(study_id);
    report.cache_hits = before.finished();  // final before this sweep: reused as they are
    report.requeued = store.requeue_stale(study_id, unix_now());
  }
  const int jobs = std::max(1, options.jobs);
  std::vector<std::thread> workers;
  c.active = jobs;
  for (int i = 0; i < jobs; ++i) workers.emplace_back(worker, std::ref(c));
  auto last_beat = std::chrono::steady_clock::now(), last_tick = last_beat;
  while (c.active > 0) {
    {
      std::lock_guard lock(c.mutex);
      if (std::chrono::steady_clock::now() - last_beat >
          std::chrono::duration<double>(options.heartbeat_s)) {
        store.heartbeat(c.owner, unix_now(), options.lease_s);
        last_beat = std::chrono::steady_clock::now();
      }
      if (std::chrono::steady_clock::now() - last_tick >
          std::chrono::duration<double>(options.tick_s)) {
        c.emit(event(SweepEvent::Kind::Tick, std::nullopt, std::nullopt));
        last_tick = std::chrono::steady_clock::now();
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& w : workers) w.join();
  std::lock_guard lock(c.mutex);
  if (!c.error.empty()) throw StoreError(c.error);
  report.counts = store.counts(study_id);
  report.computed = c.computed;
  report.cache_hits += c.cache_hits;
  report.cancelled = c.cancelled();
  report.wall_s = c.elapsed();
  return report;
}

}  // namespace shelter
