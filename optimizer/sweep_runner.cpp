#include "sweep_runner.h"

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "io/run_output.h"
#include "lease_keeper.h"
#include "lease_owner.h"
#include "run/simulation.h"
#include "scene/scene_json.h"

namespace shelter {

namespace {

double unix_now() {
  return lease_clock_now();
}

SweepEvent event(SweepEvent::Kind kind, const std::optional<ClaimedTrial>& trial,
                 const std::optional<TrialOutcome>& outcome) {
  SweepEvent e;
  e.kind = kind;
  e.trial = trial;
  e.outcome = outcome;
  return e;
}

/// The sweep's shared state; its mutex guards the counters and the event callback, and is
/// always taken before the writer's, never inside it.
struct Coordinator {
  Coordinator(StoreWriter& w, std::int64_t id, const SweepOptions& o)
      : writer(w), study_id(id), options(o) {}
  StoreWriter& writer;
  std::int64_t study_id;
  const SweepOptions& options;
  std::string owner = this_lease_owner();
  std::mutex mutex;
  int computed = 0, cache_hits = 0, lease_lost = 0;
  std::atomic<int> active{0};
  std::string error;  // first store error of a worker
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  bool cancelled() const { return options.cancel && options.cancel->load(); }
  bool draining() const { return options.drain && options.drain->load(); }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  TrialCounts counts() {
    return writer.with([&](StudyStore& s) { return s.counts(study_id); });
  }
  void emit(SweepEvent e) {  // caller holds the mutex
    if (!options.on_event) return;
    e.counts = counts();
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
      trial = c.writer.with([&](StudyStore& s) {
        return s.claim(c.study_id, c.owner, unix_now(), c.options.lease_s);
      });
      if (trial && trial->cached) {
        ++c.cache_hits;
        c.emit(event(SweepEvent::Kind::TrialFinished, trial, std::nullopt));
        continue;
      }
      if (!trial && c.counts().queued == 0) return;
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
      c.writer.with([&](StudyStore& s) {
        s.release(trial->id, c.owner, "cancelled", "sweep interrupted");
        return 0;
      });
      return;
    }
    if (c.writer.with(
            [&](StudyStore& s) { return s.finish(trial->id, c.owner, outcome, unix_now()); })) {
      ++c.computed;
      c.emit(event(SweepEvent::Kind::TrialFinished, trial, outcome));
    } else {
      ++c.lease_lost;  // requeued meanwhile: whoever claims it next stores its result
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

/// The status a sweep leaves: complete when every trial is final, cancelled when stopped by
/// the cancel flag, else queued (drained: the next start resumes it).
std::string end_status(const TrialCounts& c, bool cancelled) {
  if (c.total > 0 && c.finished() == c.total) return "complete";
  return cancelled ? "cancelled" : "queued";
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

SweepReport run_sweep(StoreWriter& writer, std::int64_t study_id, const SweepOptions& options) {
  Coordinator c(writer, study_id, options);
  SweepReport report;
  writer.with([&](StudyStore& store) {
    report.cache_hits = store.counts(study_id).finished();  // final before: reused as they are
    report.requeued = store.requeue_stale(study_id, unix_now());
    store.set_study_status(study_id, "running", "");
    return 0;
  });
  const int jobs = std::max(1, options.jobs);
  {
    LeaseKeeper keeper(writer, study_id, {c.owner, options.lease_s, options.heartbeat_s});
    std::vector<std::thread> workers;
    c.active = jobs;
    for (int i = 0; i < jobs; ++i) workers.emplace_back(worker, std::ref(c));
    auto last_tick = std::chrono::steady_clock::now();
    while (c.active > 0) {
      if (std::chrono::steady_clock::now() - last_tick >
          std::chrono::duration<double>(options.tick_s)) {
        std::lock_guard lock(c.mutex);
        c.emit(event(SweepEvent::Kind::Tick, std::nullopt, std::nullopt));
        last_tick = std::chrono::steady_clock::now();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (auto& w : workers) w.join();
  }
  std::lock_guard lock(c.mutex);
  if (!c.error.empty()) {
    writer.with([&](StudyStore& store) {
      store.release_all(study_id, c.owner, "the sweep failed: " + c.error);
      store.set_study_status(study_id, "failed", c.error);
      return 0;
    });
    throw StudyFailedError(c.error);
  }
  report.counts = c.counts();
  report.computed = c.computed;
  report.cache_hits += c.cache_hits;
  report.lease_lost = c.lease_lost;
  report.cancelled = c.cancelled();
  report.wall_s = c.elapsed();
  writer.with([&](StudyStore& store) {
    store.set_study_status(study_id, end_status(report.counts, report.cancelled), "");
    return 0;
  });
  return report;
}

}  // namespace shelter
