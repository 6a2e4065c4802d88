#pragma once
/// The one place where a study's `kind` maps to how it is planned and run: sweeps (every trial
/// known and stored up front) and optimisations (trials made one at a time by NLopt).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cost/study_time.h"
#include "execution/remote_runners.h"
#include "search/design_evaluator.h"
#include "store/lease_terms.h"
#include "store/store_writer.h"
#include "study/study_resolution.h"

namespace shelter {

/// A checked study, nothing written yet: the scenes it will run and how to store it.
struct StudyPlan {
  std::string name;                ///< the study's name
  std::vector<TrialPoint> points;  ///< trials known up front (cost-checked before queueing)
  std::function<std::int64_t(StudyStore&, bool& created)> create;  ///< writes the study
  /// Its predicted wall time with `jobs` trials at once on `threads` threads each, given what
  /// the store holds (study_time.h, the prediction `--estimate` prints).
  std::function<StudyTime(StudyStore&, const CostModel&, int threads, int jobs)> predict;
};

/// How a running study is steered by the job queue.
struct JobControl {
  const std::atomic<bool>* cancel = nullptr;  ///< set: running trials end now (cancelled)
  const std::atomic<bool>* drain = nullptr;   ///< set: claim nothing more, let running finish
  int threads_per_trial = 1;                  ///< OpenMP threads of each trial
  LeaseTerms lease;                           ///< lease and heartbeat of a running trial
  RemoteRunners* remote = nullptr;            ///< sweeps' trials run there when set (HTTP workers)
  int remote_slots = 0;                       ///< trials of a sweep out with remote runners at once
  /// Optional: wraps an optimisation's evaluator (ServerConfig::wrap_evaluator).
  std::function<std::unique_ptr<DesignEvaluator>(DesignEvaluator&)> wrap_evaluator;
};

/// One kind of study.
struct StudyKind {
  std::string name;  ///< the `kind` of a study document
  /// Validates a document and resolves its scenes; throws InputError with JSON paths.
  std::function<StudyPlan(const nlohmann::json& doc, const SceneLoader& load)> plan;
  /// Runs a stored study until done, cancelled or drained, through the process's one writer;
  /// stores the study's status (running, then complete, cancelled, queued or failed).
  std::function<void(StoreWriter& writer, std::int64_t id, const JobControl& control,
                     const SceneLoader& load)>
      run;
  /// Whether a study just submitted (new or again) has work for a worker.
  std::function<bool(StudyStore& store, const StudyRecord& study)> needs_run;
  /// Whether a stored study was interrupted and is resumed when the server starts (a failed
  /// study never is: it waits for a retry).
  std::function<bool(StudyStore& store, const StudyRecord& study)> resume_at_start;
};

/// Every kind this server runs, in one table.
const std::vector<StudyKind>& study_kinds();

/// The kind a study document names (absent = "sweep"); throws InputError at /kind when it is
/// not a string or not a kind this server runs.
const StudyKind& study_kind_of(const nlohmann::json& doc);

/// The kind of a stored study; nullptr when this server cannot run it.
const StudyKind* find_study_kind(const std::string& name);

}  // namespace shelter
