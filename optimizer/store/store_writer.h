#pragma once
/// The one connection of a process that writes the store: a StudyStore
/// behind a mutex. Sweep workers, optimisation trials, server jobs and request threads all
/// hand their writes to it through with(); no other connection of the process writes.
#include <mutex>
#include <string>

#include "store/study_store.h"

namespace shelter {

/// The process's single writing connection to a store file.
class StoreWriter {
 public:
  /// Opens (and migrates) the store file; throws StoreError.
  explicit StoreWriter(const std::string& file) : store_(file) {}
  StoreWriter(const StoreWriter&) = delete;
  StoreWriter& operator=(const StoreWriter&) = delete;

  /// Runs `f(store)` while holding the connection: one caller at a time, never nested.
  template <class F>
  auto with(F&& f) {
    std::lock_guard lock(mutex_);
    return f(store_);
  }

 private:
  std::mutex mutex_;
  StudyStore store_;
};

}  // namespace shelter
