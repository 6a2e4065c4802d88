#pragma once
/// The states of a trial and of a study. Code compares these enums; their string form exists
/// only where a state leaves the process or is read back: the store's columns, the wire to a
/// remote runner, the HTTP API, exports and printed tables.
#include <optional>
#include <string>
#include <string_view>

namespace shelter {

/// Where a trial stands.
enum class TrialState {
  Queued,     ///< waiting for a runner
  Running,    ///< held by a runner under a lease
  Complete,   ///< ran to its end: its metrics are results
  Unstable,   ///< the run went numerically wrong: its reason is stored, its metrics are not results
  Failed,     ///< could not run (a bad scene, a runner's error)
  Pruned,     ///< stopped early by the pruning rule, or skipped by a design constraint
  Cancelled,  ///< stopped by a request; queued again when its study resumes
};

/// True for a trial whose outcome is final: complete, unstable, failed or pruned.
bool is_final(TrialState s);

/// The trial state's stored and wire name ("queued", "running", "complete", ...).
const char* state_name(TrialState s);

/// The trial state of a stored or wire name; empty for any other text.
std::optional<TrialState> trial_state_named(std::string_view name);

/// Where a study stands.
enum class StudyState {
  Queued,     ///< waiting for (or between) runs
  Running,    ///< a runner works on it
  Complete,   ///< every trial final, or the search stopped by its own rule
  Cancelled,  ///< stopped by a request
  OutOfTime,  ///< an optimisation stopped by its wall-time budget
  Failed,     ///< its run threw; waits for a retry
};

/// The study state's stored and API name ("queued", ..., "out of time", "failed").
const char* state_name(StudyState s);

/// The study state of a stored or API name; empty for any other text.
std::optional<StudyState> study_state_named(std::string_view name);

/// The name of a study's state, "" for a study stored without one.
std::string state_text(const std::optional<StudyState>& s);

}  // namespace shelter
