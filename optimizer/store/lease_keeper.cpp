#include "store/lease_keeper.h"

#include <chrono>

namespace shelter {

double lease_clock_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

LeaseKeeper::LeaseKeeper(StoreWriter& writer, std::int64_t study_id, std::string owner,
                         LeaseTerms terms)
    : writer_(writer), study_id_(study_id), owner_(std::move(owner)), terms_(terms) {
  thread_ = std::thread([this] { beat(); });
}

LeaseKeeper::~LeaseKeeper() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LeaseKeeper::beat() {
  const auto period = std::chrono::duration<double>(terms_.heartbeat_s());
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
    try {
      writer_.with([&](StudyStore& store) {
        store.heartbeat(study_id_, owner_, lease_clock_now(), terms_.lease_s);
        return 0;
      });
    } catch (const StoreError&) {
      // The next beat tries again; a lease that runs out meanwhile is requeued, and the
      // trial's finish() then reports the lost lease.
    }
  }
}

}  // namespace shelter
