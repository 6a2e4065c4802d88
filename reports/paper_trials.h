#pragma once
/// The stored trials that are seed cases (paper_cases.h), from every study of a store, and
/// the lookup of one case's metric with the reason when it cannot be had.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "reports/paper_cases.h"
#include "store/study_store.h"

namespace shelter {

/// A stored trial that is a seed case.
struct PaperTrial {
  PaperCase what;                         ///< the case its resolved scene is
  std::int64_t id = 0;                    ///< trial row id
  std::int64_t study_id = 0;              ///< its study's row id
  std::string study;                      ///< name of its study
  int number = 0;                         ///< its grid position in the study
  TrialState status = TrialState::Queued;  ///< trial state
  std::string reason;                     ///< why, when not complete
  std::string scene_hash;                 ///< sha256 of its scene
  std::string physics_hash;               ///< sha256 of its scene without name and description
  std::map<std::string, double> metrics;  ///< named metrics (NaN: stored as NULL)
};

/// Every trial of every study in the store whose scene is a seed case, in study then grid order.
std::vector<PaperTrial> collect_paper_trials(StudyStore& store);

/// "trial 7 (paper_2017_moored #3)".
std::string trial_label(const PaperTrial& t);

/// One metric of one case, or why there is none.
struct PaperValue {
  std::optional<double> value;        ///< the metric, when available
  std::string missing;                ///< why not, when not
  const PaperTrial* trial = nullptr;  ///< the trial it came from (null when none)
};

/// The trials of a store, looked up by case.
class PaperTrials {
 public:
  /// Holds the trials (collect_paper_trials).
  explicit PaperTrials(std::vector<PaperTrial> trials) : trials_(std::move(trials)) {}
  /// The complete trial of a case; null with `why` set when the case has no trial, none
  /// complete (unfinished, unstable, failed) or complete trials of different scenes (scenes
  /// that differ only in name and description are the same).
  const PaperTrial* find(const PaperCase& c, std::string& why) const;
  /// A metric of a case: missing (with the reason) when find fails or the trial lacks it.
  PaperValue metric(const PaperCase& c, const std::string& name) const;
  /// Every trial held.
  const std::vector<PaperTrial>& all() const { return trials_; }

 private:
  std::vector<PaperTrial> trials_;
};

}  // namespace shelter
