#pragma once
/// What a scene would cost to run, estimated before it runs: particles x time steps (the size;
/// cost_model.h turns it into seconds and memory on this machine).
#include <string>

#include "scene/scene.h"

namespace shelter {

/// A scene's estimated size and work.
struct CostEstimate {
  double particles = 0;    ///< fluid and wall particles (the solver's estimate)
  double dt = 0;           ///< time step from the CFL and viscous limits (s)
  double steps = 0;        ///< end time / dt
  double cost = 0;         ///< particles x steps ("particle-steps")
  std::string scene_hash;  ///< the scene judged (set by whoever knows it)
};

/// Estimates a validated scene: dt = CFL min(h / (c0 + v), 0.125 h^2 / nu) with the speed v
/// taken as c0 / 10 (the weakly compressible assumption that sets c0 = 10 sqrt(2 g H)).
CostEstimate estimate_cost(const Scene& scene);

}  // namespace shelter
