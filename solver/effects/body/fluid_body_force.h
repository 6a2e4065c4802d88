#pragma once
/// Force and moment of the fluid on the shelter, summed over its boundary particles (seed
/// Eq. 9): F_b = sum_a m_a m_b (p_a + p_b) / (rho_a rho_b) grad_a W_ab, the reaction to the
/// pressure force the body exerts on each fluid particle a in pressure_wcsph (fluid tension is
/// not transmitted, as there), plus the momentum the wall_contact safeguard removed from fluid
/// moving into the hull over the step, divided by dt (Newton's third law: without it that part
/// of the water's load would vanish). The moment is taken about the centre of gravity. Each body
/// particle sums its own fluid neighbours and the totals are added in a fixed order, so the
/// result does not depend on the thread count.
///
/// Under WCSPH the same sum is read off the fluid's side instead (from_fluid_reaction): the pair
/// loop already evaluates every fluid-hull pair's pressure term for the fluid's acceleration and
/// keeps the hull's part of it, a_a^hull; by Newton's third law F_b = -m_a sum_a a_a^hull, and
/// since each pair's force lies along x_a - x_b its moment about the centre of gravity is the
/// same taken at the fluid particle: M_b = -m_a sum_a (x_a - x_cog) x a_a^hull. This spares the
/// second search over the hull's neighbours (in single precision the sum is then in float, as the
/// fluid's own force is). The separate pass stays selectable (RunOptions::body_force_pass).
#include "effects/effect.h"

namespace shelter {

/// Fills st.body_force and st.body_moment after the fluid force pass.
class FluidBodyForce : public Effect {
 public:
  /// from_fluid_reaction: sum the reaction of st.fluid_hull_acc (the WCSPH pair loop keeps it)
  /// instead of searching the fluid round each hull particle.
  explicit FluidBodyForce(bool from_fluid_reaction = false)
      : from_fluid_reaction_(from_fluid_reaction) {}
  std::string name() const override { return "fluid_body_force"; }
  std::vector<StageAccess> access() const override;
  void run(Stage stage, SimState& st) override;

 private:
  /// The load and moment summed over the hull's particles (the separate pass).
  void sum_over_hull(SimState& st, Eigen::Vector3d& total, Eigen::Vector3d& moment);
  /// The load and moment as the reaction to the hull's part of the fluid's acceleration.
  static void sum_fluid_reaction(const SimState& st, Eigen::Vector3d& total,
                                 Eigen::Vector3d& moment);

  bool from_fluid_reaction_ = false;
  std::vector<Eigen::Vector3d> per_particle_;
};

}  // namespace shelter
