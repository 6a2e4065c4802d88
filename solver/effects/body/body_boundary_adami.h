#pragma once
/// The hull as a boundary for the fluid: the body particles carry a pressure extrapolated from
/// the fluid, and the body's pair terms act in the fluid loop. The fluid slides freely along the
/// hull (the seed's free-slip condition). Two extrapolations (`resolution.hull_boundary`):
/// - "adami" (default): Adami, Hu & Adams (2012) Eq. 27 at the particle itself
///   (wall_boundary_adami.h).
/// - "first_order": each particle's pressure is the linear fit p_g + grad p . (x_b - x_g)
///   of the fluid around its ghost node x_g, its mirror image across the nearest face, as the
///   ghost-node extrapolation of the modified dynamic boundary condition (mDBC) of English,
///   Dominguez, Vacondio et al. (2022), Comput. Part. Mech. 9, 1-15, section 2 (there for the
///   density; here for the pressure), with the first-order consistent kernel estimate of Liu &
///   Liu (2006), Appl. Numer. Math. 56, 19-36, written as a kernel-weighted least-squares fit.
///   Where the ghost's neighbours do not span three directions (a thin sheet, a splash), it falls
///   back to the kernel average at the ghost plus the hydrostatic rise to the particle, as Adami
///   Eq. 27. A kernel average sees the fluid up to 2h away, so where the pressure rises towards the
///   face (a bore's stagnation zone) Adami's value reads low and the face pushes back less than the
///   fluid behind pushes in; the fit follows the rise (docs/solver.md, "The hull's boundary
///   pressure", has what each does to the load and to the wall_contact safeguard's share).
/// In single precision the Adami sums run in float (core/float_passes.h); the first-order fit
/// runs in double over the fluid's double fields (the hull has few particles) and refreshes the
/// float copy the pair loop reads.
#include "core/float_passes.h"
#include "effects/effect.h"

namespace shelter {

/// Sets the pressure of the body particles each step.
class BodyBoundaryAdami : public Effect {
 public:
  /// single: float pair loop (in the given build); first_order: the ghost-node fit instead of
  /// Adami's average.
  BodyBoundaryAdami(bool single, bool first_order, FloatBuild build = best_float_build())
      : single_(single), first_order_(first_order), build_(build) {}
  std::string name() const override { return "body_boundary_adami"; }
  std::vector<StageAccess> access() const override;
  void add_pair_terms(PairTerms& t) const override { t.body = true; }
  void run(Stage stage, SimState& st) override;

 private:
  bool single_, first_order_;
  FloatBuild build_;
};

/// The first-order ghost-node pressure (see BodyBoundaryAdami) of every particle of `body`,
/// whose `ghost` holds the offsets to the ghost nodes in body axes.
void ghost_node_pressure(SimState& st, WallParticles& body);

}  // namespace shelter
