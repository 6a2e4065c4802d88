#pragma once
/// Outflow faces: fluid particles that pass an outflow face leave the simulation, and their
/// number (and so their mass) is accounted in the run summary.
#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

/// Removes fluid beyond the outflow faces of the domain.
class Outflow : public Effect {
 public:
  /// Reads the outflow faces of the scene.
  explicit Outflow(const Scene& scene);
  std::string name() const override { return "outflow"; }
  std::vector<StageAccess> access() const override;
  void run(Stage stage, SimState& st) override;

 private:
  std::vector<Face> faces_;
  Box box_;
  std::vector<std::uint32_t> keep_;
};

/// Removes, in place and keeping order, the fluid particles for which `gone(i)` is true;
/// returns how many were removed.
template <class Pred>
std::size_t remove_fluid_if(FluidParticles& f, std::vector<std::uint32_t>& keep, Pred gone) {
  keep.clear();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!gone(i)) keep.push_back(static_cast<std::uint32_t>(i));
  const std::size_t removed = f.size() - keep.size();
  if (removed) f.permute(keep, keep.size());
  return removed;
}

}  // namespace shelter
