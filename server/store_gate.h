#pragma once
/// The HTTP side's connection to the store: one StudyStore behind one mutex, so request
/// threads never use the connection at the same time.
#include <mutex>
#include <string>

#include "study_store.h"

namespace shelter {

/// A StudyStore reached only through with().
class StoreGate {
 public:
  /// Opens (and migrates) the store file.
  explicit StoreGate(const std::string& file) : store_(file) {}
  /// Runs `f(store)` while holding the connection.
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
