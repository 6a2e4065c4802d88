#pragma once
/// Cell-linked neighbour search with particles re-sorted by cell every step (counting sort;
/// Green 2010, "Particle simulation using CUDA", §2; DualSPHysics' cell ordering), and removal
/// of fluid that left the domain: through an open face it is counted as `left_domain`; a
/// particle more than half a spacing past a wall face is a leak, which ends the run unstable.
#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

/// Sorts fluid by cell, bins walls once, removes fluid outside the domain.
class NeighbourGrid : public Effect {
 public:
  /// Reads the domain box, its walls and periodic axes.
  explicit NeighbourGrid(const Scene& scene);
  std::string name() const override { return "neighbour_grid"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;

 private:
  void sort_fluid(SimState& st);
  Box box_;
  std::vector<Face> walls_;
  std::array<bool, 3> periodic_;
  double tolerance_;  // how far past a wall face a particle centre may be (0.5 dp)
  std::vector<std::uint32_t> order_, cell_, counts_, keep_;
};

}  // namespace shelter
