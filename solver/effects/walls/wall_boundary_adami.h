#pragma once
/// Generalised wall boundary condition of Adami, Hu & Adams (2012), J. Comput. Phys. 231,
/// 7057-7075, Eq. 27: wall pressure extrapolated from the fluid with the hydrostatic
/// correction, p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf, and the
/// wall density from the equation of state. Walls are fixed (a_w = 0); the fluid slides freely
/// along them (no viscous term with walls), as in the seed's side and bottom walls, unless the
/// scene asks for no slip: then the walls carry the ghost velocity -v_f (Adami Eq. 22) and the
/// viscous terms act between fluid and walls.
///
/// In single precision (`resolution.precision`) the sums run in float (core/float_passes.h) over
/// the fluid copy that pressure_wcsph refreshed earlier in the same stage.
#include "core/float_passes.h"
#include "effects/effect.h"

namespace shelter {

/// Adami Eq. 27 for one set of boundary particles (walls or a body at rest), from the fluid.
void adami_boundary_pressure(SimState& st, WallParticles& boundary, bool no_slip);

/// Sets the pressure and density of every boundary particle near the fluid.
class WallBoundaryAdami : public Effect {
 public:
  /// no_slip: extrapolate the ghost velocity for viscous wall terms; single: float sums, in
  /// the given build of the float passes.
  WallBoundaryAdami(bool no_slip, bool single, FloatBuild build = best_float_build())
      : no_slip_(no_slip), single_(single), build_(build) {}
  void add_pair_terms(PairTerms& t) const override { t.no_slip = no_slip_; }
  std::string name() const override { return "wall_boundary_adami"; }
  std::vector<StageAccess> access() const override;
  void init(SimState& st) override;
  void run(Stage stage, SimState& st) override;

 private:
  bool no_slip_, single_;
  FloatBuild build_;
};

}  // namespace shelter
