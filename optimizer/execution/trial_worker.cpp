#include "execution/trial_worker.h"

#include <atomic>
#include <chrono>
#include <thread>

#include "execution/trial_run.h"

namespace shelter {

namespace {

/// How often a running trial's link is kept (heartbeats are sent at the link's own period).
constexpr auto kKeepTick = std::chrono::milliseconds(20);

}  // namespace

int run_handed_trials(TrialLink& link) {
  int reported = 0;
  while (!link.stopping()) {
    const std::optional<HandedTrial> handed = link.next();
    if (!handed) continue;
    std::atomic<bool> cancel{false}, done{false};
    bool cancelled = false;
    TrialOutcome outcome;
    std::thread run([&] {
      outcome = simulate_trial(handed->trial, {handed->threads, &cancel, std::nullopt}, cancelled);
      done = true;
    });
    bool taken_back = false;
    while (!done.load()) {
      std::this_thread::sleep_for(kKeepTick);
      if (link.stopping()) cancel = true;
      if (!taken_back && !link.keep(*handed)) taken_back = cancel = true;
    }
    run.join();
    if (taken_back) continue;  // the coordinator has it again: nothing to send
    if (cancelled) {           // stopped by this worker
      link.hand_back(*handed);
      continue;
    }
    link.report(*handed, outcome);
    ++reported;
  }
  return reported;
}

}  // namespace shelter
