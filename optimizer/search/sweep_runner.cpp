#include "search/sweep_runner.h"

#include <chrono>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "execution/trial_run.h"
#include "execution/trial_wire.h"
#include "store/lease_keeper.h"
#include "store/lease_owner.h"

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
struct SweepRun {
  SweepRun(StoreWriter& w, std::int64_t id, const SweepOptions& o)
      : writer(w), study_id(id), options(o) {}
  StoreWriter& writer;
  std::int64_t study_id;
  const SweepOptions& options;
  std::string owner = this_lease_owner();
  std::mutex mutex;
  int computed = 0, cache_hits = 0, lease_lost = 0, runner_lost = 0;
  std::atomic<bool> exhausted{false};  // a claim found nothing queued: remote waits give up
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

/// A reserved remote runner, freed unless it was handed a trial (also when a store error
/// unwinds the worker).
class Reservation {
 public:
  explicit Reservation(RemoteRunners* pool) : pool_(pool) {}
  ~Reservation() { free(); }
  Reservation(const Reservation&) = delete;
  Reservation& operator=(const Reservation&) = delete;
  bool has_runner() const { return runner_ >= 0; }
  bool take(const std::function<bool()>& give_up) {
    runner_ = pool_->reserve(give_up);
    return has_runner();
  }
  int hand_over() { return std::exchange(runner_, -1); }
  void free() {
    if (has_runner()) pool_->unreserve(hand_over());
  }

 private:
  RemoteRunners* pool_;
  int runner_ = -1;
};

/// Runs a claimed trial here or on the reserved runner; `lost` (with `why`) when the runner was.
TrialOutcome run_claimed(SweepRun& c, const ClaimedTrial& trial, Reservation& reserved,
                         bool& cancelled, bool& lost, std::string& why) {
  cancelled = lost = false;
  if (!c.options.remote)
    return simulate_trial(trial, {c.options.threads_per_job, c.options.cancel, std::nullopt},
                          cancelled);
  TrialOutcome outcome;
  const int runner = reserved.hand_over();
  switch (c.options.remote->run(runner, trial, c.options.cancel, outcome, why)) {
    case RemoteEnd::Done:
      outcome = accepted_remote_outcome(trial, std::move(outcome));
      break;
    case RemoteEnd::Cancelled:
      cancelled = true;
      break;
    case RemoteEnd::Lost:
      lost = true;
      break;
  }
  return outcome;
}

/// One of the sweep's threads: claims, runs and stores trials until none is left to claim.
void claim_and_run(SweepRun& c) {
  Reservation reserved(c.options.remote);
  // A wait for a runner ends when the sweep stops or nothing is left to claim (looked up at
  // most twice a second; a trial lost later returns to its own worker, which claims it again).
  auto looked = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  bool none_queued = false;
  const auto give_up = [&] {
    if (c.cancelled() || c.draining() || c.exhausted.load()) return true;
    if (std::chrono::steady_clock::now() - looked > std::chrono::milliseconds(500)) {
      looked = std::chrono::steady_clock::now();
      none_queued = c.counts().queued == 0;
    }
    return none_queued;
  };
  for (;;) {
    if (c.options.remote && !reserved.has_runner() && !reserved.take(give_up)) return;
    std::optional<ClaimedTrial> trial;
    {
      std::lock_guard lock(c.mutex);
      if (c.cancelled() || c.draining()) return;
      trial = c.writer.with([&](StudyStore& s) {
        return s.claim(c.study_id, c.owner, unix_now(), c.options.lease.lease_s);
      });
      if (trial && trial->cached) {
        ++c.cache_hits;
        c.emit(event(SweepEvent::Kind::TrialFinished, trial, std::nullopt));
        continue;
      }
      if (!trial && c.counts().queued == 0) {
        c.exhausted = true;
        return;
      }
    }
    if (!trial) {  // queued trials wait for a running trial of the same scene
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    bool cancelled = false, lost = false;
    std::string why;
    TrialOutcome outcome = run_claimed(c, *trial, reserved, cancelled, lost, why);
    std::lock_guard lock(c.mutex);
    if (lost) {  // back to the queue: this or another worker claims it again
      c.writer.with([&](StudyStore& s) {
        s.release(trial->id, c.owner, TrialState::Queued, "runner lost: " + why);
        return 0;
      });
      ++c.runner_lost;
      c.exhausted = false;
      SweepEvent e = event(SweepEvent::Kind::TrialRequeued, trial, std::nullopt);
      e.message = why;
      c.emit(std::move(e));
      continue;
    }
    if (cancelled) {
      c.writer.with([&](StudyStore& s) {
        s.release(trial->id, c.owner, TrialState::Cancelled, "sweep interrupted");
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

void sweep_thread(SweepRun& c) {
  try {
    claim_and_run(c);
  } catch (const std::exception& e) {
    std::lock_guard lock(c.mutex);
    if (c.error.empty()) c.error = e.what();
  }
  --c.active;
}

/// The status a sweep leaves: complete when every trial is final, cancelled when stopped by
/// the cancel flag, else queued (drained: the next start resumes it).
StudyState end_status(const TrialCounts& c, bool cancelled) {
  if (c.total > 0 && c.finished() == c.total) return StudyState::Complete;
  return cancelled ? StudyState::Cancelled : StudyState::Queued;
}

}  // namespace

SweepReport run_sweep(StoreWriter& writer, std::int64_t study_id, const SweepOptions& options) {
  SweepRun c(writer, study_id, options);
  SweepReport report;
  writer.with([&](StudyStore& store) {
    report.cache_hits = store.counts(study_id).finished();  // final before: reused as they are
    report.requeued = store.requeue_stale(study_id, unix_now());
    store.set_study_status(study_id, StudyState::Running, "");
    return 0;
  });
  const int jobs = std::max(1, options.jobs);
  {
    LeaseKeeper keeper(writer, study_id, c.owner, options.lease);
    std::vector<std::thread> workers;
    c.active = jobs;
    for (int i = 0; i < jobs; ++i) workers.emplace_back(sweep_thread, std::ref(c));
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
      store.set_study_status(study_id, StudyState::Failed, c.error);
      return 0;
    });
    throw StudyFailedError(c.error);
  }
  report.counts = c.counts();
  report.computed = c.computed;
  report.cache_hits += c.cache_hits;
  report.lease_lost = c.lease_lost;
  report.runner_lost = c.runner_lost;
  report.cancelled = c.cancelled();
  report.wall_s = c.elapsed();
  writer.with([&](StudyStore& store) {
    store.set_study_status(study_id, end_status(report.counts, report.cancelled), "");
    return 0;
  });
  return report;
}

}  // namespace shelter
