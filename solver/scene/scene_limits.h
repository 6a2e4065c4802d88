#pragma once
/// Limits a scene is validated against that are not part of it.
#include <limits>

namespace shelter {

/// Limits applied while validating a scene.
struct SceneLimits {
  double max_particles = 5.0e6;  ///< cap on the estimated particle count
  /// Limits that refuse no scene for its size (for scenes already accepted once, and plans).
  static constexpr SceneLimits unlimited() { return {std::numeric_limits<double>::infinity()}; }
};

}  // namespace shelter
