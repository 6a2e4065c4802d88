#pragma once
/// Force and moment of the fluid on the shelter, summed over its boundary particles (seed
/// Eq. 9): F_b = sum_a m_a m_b (p_a + p_b) / (rho_a rho_b) grad_a W_ab, the reaction to the
/// pressure force the body exerts on each fluid particle a in pressure_wcsph (fluid tension is
/// not transmitted, as there), plus the momentum the wall_contact safeguard removed from fluid
/// moving into the hull over the step, divided by dt (Newton's third law: without it that part
/// of the water's load would vanish). The moment is taken about the centre of gravity. Each body
/// particle sums its own fluid neighbours and the totals are added in a fixed order, so the
/// result does not depend on the thread count.
#include "effects/effect.h"

namespace shelter {

/// Fills st.body_force and st.body_moment after the fluid force pass.
class FluidBodyForce : public Effect {
 public:
  std::string name() const override { return "fluid_body_force"; }
  std::vector<StageAccess> access() const override;
  void run(Stage stage, SimState& st) override;

 private:
  std::vector<Eigen::Vector3d> per_particle_;
};

}  // namespace shelter
