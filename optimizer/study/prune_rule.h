#pragma once
/// The pruning rule of an optimisation's search: a run stops early once the certain
/// part of a max-type metric is above a threshold (running_max.h). Plain data, so that it can
/// travel with a trial to a remote runner (trial_wire.h).
#include <string>

namespace shelter {

/// Stop the run once the certain part of `metric`'s maximum exceeds `above`.
struct PruneRule {
  std::string metric;  ///< a prunable metric (running_max.h)
  double above = 0;    ///< the threshold
};

/// The metric a pruned trial stores its bound under: "<metric>_so_far".
inline std::string pruned_bound_metric(const std::string& metric) {
  return metric + "_so_far";
}

}  // namespace shelter
