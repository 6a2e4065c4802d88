#pragma once
/// The heartbeat of one lease model for sweep and optimisation trials alike: while a study
/// runs, a thread renews this process's leases on the study's running trials every
/// LeaseTerms::heartbeat_s() through the store's one writer.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "store/lease_terms.h"
#include "store/store_writer.h"

namespace shelter {

/// Renews `owner`'s leases on the running trials of one study until destroyed.
class LeaseKeeper {
 public:
  /// Starts the heartbeat thread.
  LeaseKeeper(StoreWriter& writer, std::int64_t study_id, std::string owner, LeaseTerms terms);
  /// Stops and joins the thread.
  ~LeaseKeeper();
  LeaseKeeper(const LeaseKeeper&) = delete;
  LeaseKeeper& operator=(const LeaseKeeper&) = delete;

 private:
  void beat();

  StoreWriter& writer_;
  std::int64_t study_id_;
  std::string owner_;  // "host:pid" of the holder (lease_owner.h)
  LeaseTerms terms_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

/// Unix time now (s), the clock of leases.
double lease_clock_now();

}  // namespace shelter
