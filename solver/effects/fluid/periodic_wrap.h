#pragma once
/// Brings a drifted position back into the domain along its periodic axes (shared by the
/// integrators of both schemes).
#include <Eigen/Core>
#include <array>

#include "scene/scene.h"

namespace shelter {

/// The periodic axes of a scene's domain and their extent.
class PeriodicWrap {
 public:
  /// Reads the box and the periodic axes from the scene.
  explicit PeriodicWrap(const Scene& s) : periodic_(s.domain.periodic) {
    for (int a = 0; a < 3; ++a) {
      lo_[a] = s.domain.box.min[a];
      len_[a] = s.domain.box.max[a] - s.domain.box.min[a];
    }
  }
  /// Wraps x into [lo, lo + len) on each periodic axis (a step moves less than one period).
  void apply(Eigen::Vector3d& x) const {
    for (int a = 0; a < 3; ++a)
      if (periodic_[a]) {
        if (x[a] < lo_[a]) x[a] += len_[a];
        else if (x[a] >= lo_[a] + len_[a]) x[a] -= len_[a];
      }
  }

 private:
  Eigen::Vector3d lo_, len_;
  std::array<bool, 3> periodic_;
};

}  // namespace shelter
