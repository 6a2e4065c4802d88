#pragma once
/// Fickian particle shifting of Lind, Xu, Stansby & Rogers (2012), J. Comput. Phys. 231,
/// 1499-1523, Eqs. 12-14: after each step every fluid particle moves by
/// dr_a = -D grad C_a, D = A h |v_a| dt (A = 2, their value), with the concentration gradient
/// grad C_a = sum_b V_b (1 + R (W_ab / W(dp))^n) grad_a W_ab (R = 0.2, n = 4, their Eq. 13) over
/// the fluid, the walls and the hull, which pushes particles from crowded to sparse places and
/// keeps the distribution uniform. At the free surface (core/free_surface.h) only the part of
/// dr tangent to the surface is applied (normal n = grad C / |grad C|, their §2.3), so the
/// surface does not diffuse. A step's shift is capped at 0.1 h (our safeguard, never reached
/// in the validation cases: its largest value is in the numerics as shifting_max_over_dp).
/// Velocities are not re-interpolated to the shifted positions (Lind's Taylor correction is
/// left out: its change is second order in dr). Runs with either scheme (`fluid.shifting`).
#include <Eigen/Core>
#include <vector>

#include "effects/effect.h"
#include "scene/scene.h"

namespace shelter {

class PressureIsph;

/// Shifts fluid particles after the velocity update of a step.
class ParticleShifting : public Effect {
 public:
  /// Reads dp from the scene. With `separate_pass` the concentration gradient is summed by a
  /// pass of its own over the neighbours (the path before the divergence pass summed it, kept to
  /// measure against; the same sums, bit for bit).
  ParticleShifting(const Scene& scene, bool separate_pass)
      : dp_(scene.resolution.dp), separate_pass_(separate_pass) {}
  std::string name() const override { return "particle_shifting"; }
  std::vector<StageAccess> access() const override;
  void connect(const std::vector<Effect*>& all) override;
  void run(Stage stage, SimState& st) override;
  void finish(SimState& st) override { st.numerics["shifting_max_over_dp"] = max_shift_ / dp_; }

  /// Lind et al. (2012): A in D = A h |v| dt.
  static constexpr double kA = 2.0;
  /// Lind et al. (2012) Eq. 13: R and n of the anti-clustering term.
  static constexpr double kR = 0.2;
  /// Exponent n of the anti-clustering term.
  static constexpr int kN = 4;

 private:
  /// Moves every fluid particle by the shift of its concentration gradient; tangent to the
  /// surface at a flagged particle.
  void apply_shift(SimState& st, const std::vector<Eigen::Vector3d>& gradient,
                   const std::vector<unsigned char>& surface);
  /// The step with the concentration gradient summed by a pass of its own.
  void run_separate_pass(SimState& st);

  double dp_;
  bool separate_pass_;
  PressureIsph* isph_ = nullptr;  // its free-surface flags and gradient, when the scheme is isph
  std::vector<double> div_r_;
  std::vector<Eigen::Vector3d> gradient_;  // grad C when no Poisson pass summed it
  std::vector<unsigned char> free_surface_;
  std::vector<Eigen::Vector3d> shift_;
  double max_shift_ = 0;
};

}  // namespace shelter
