#pragma once
/// The terms under which a runner holds a trial, one set for every kind of runner: this
/// process's threads and HTTP workers hold a lease in the store that a heartbeat renews; MPI
/// ranks, which talk to their coordinator over a fast link, prove they are alive more often and
/// are given up sooner. Optuna's RDB storage keeps the same two numbers (a heartbeat interval and
/// a grace period after which a silent trial is failed) for its zombie trials.

namespace shelter {

/// Lease, heartbeat, grace and silence of a trial's runner.
struct LeaseTerms {
  double lease_s = 30;  ///< a lease runs out this long after its last renewal
  double grace_s = 30;  ///< at a server's stop, how long running trials may still finish
  /// An MPI rank (or the coordinator, as a rank sees it) silent this long is gone, with its trial.
  double rank_silence_s = 10;

  /// How often a lease is renewed: four renewals a lease, so one late or lost heartbeat never
  /// costs a trial.
  double heartbeat_s() const { return lease_s / 4; }
  /// How often an MPI rank and its coordinator signal that they are alive: ten a silence.
  double rank_beat_s() const { return rank_silence_s / 10; }
};

}  // namespace shelter
