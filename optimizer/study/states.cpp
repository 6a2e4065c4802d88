#include "study/states.h"

#include <array>
#include <utility>

namespace shelter {

namespace {

constexpr std::array<std::pair<TrialState, const char*>, 7> kTrialNames = {{
    {TrialState::Queued, "queued"},
    {TrialState::Running, "running"},
    {TrialState::Complete, "complete"},
    {TrialState::Unstable, "unstable"},
    {TrialState::Failed, "failed"},
    {TrialState::Pruned, "pruned"},
    {TrialState::Cancelled, "cancelled"},
}};

constexpr std::array<std::pair<StudyState, const char*>, 6> kStudyNames = {{
    {StudyState::Queued, "queued"},
    {StudyState::Running, "running"},
    {StudyState::Complete, "complete"},
    {StudyState::Cancelled, "cancelled"},
    {StudyState::OutOfTime, "out of time"},
    {StudyState::Failed, "failed"},
}};

template <class State, std::size_t N>
const char* name_of(const std::array<std::pair<State, const char*>, N>& names, State s) {
  for (const auto& [state, name] : names)
    if (state == s) return name;
  return "?";
}

template <class State, std::size_t N>
std::optional<State> named(const std::array<std::pair<State, const char*>, N>& names,
                           std::string_view text) {
  for (const auto& [state, name] : names)
    if (text == name) return state;
  return std::nullopt;
}

}  // namespace

bool is_final(TrialState s) {
  return s == TrialState::Complete || s == TrialState::Unstable || s == TrialState::Failed ||
         s == TrialState::Pruned;
}

const char* state_name(TrialState s) {
  return name_of(kTrialNames, s);
}

std::optional<TrialState> trial_state_named(std::string_view name) {
  return named(kTrialNames, name);
}

const char* state_name(StudyState s) {
  return name_of(kStudyNames, s);
}

std::optional<StudyState> study_state_named(std::string_view name) {
  return named(kStudyNames, name);
}

std::string state_text(const std::optional<StudyState>& s) {
  return s ? state_name(*s) : "";
}

}  // namespace shelter
