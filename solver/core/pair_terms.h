#pragma once
/// The terms evaluated inside the fluid pair loop rather than in a pass of their own: which
/// of density diffusion, artificial and laminar viscosity the loop adds, and whether walls and
/// the hull take part.

namespace shelter {

/// Terms that are evaluated inside the fluid pair loop rather than in a pass of their own.
struct PairTerms {
  double delta = 0;   ///< delta-SPH coefficient (0 = no density diffusion)
  /// The diffusion subtracts the renormalised density gradient (Antuono et al. 2010) rather than
  /// the hydrostatic one (Fourtakas et al. 2019).
  bool renormalised = false;
  double alpha = 0;   ///< Monaghan artificial viscosity (0 = off)
  double nu = 0;      ///< laminar kinematic viscosity (0 = off)
  bool no_slip = false;  ///< viscous terms also act between fluid and walls
  bool body = false;     ///< a shelter's boundary particles take part in the loop
};

}  // namespace shelter
