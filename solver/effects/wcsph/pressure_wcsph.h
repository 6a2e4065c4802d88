#pragma once
/// Weakly compressible SPH: pressure from density, then one pass over each fluid particle's
/// fluid, wall and hull neighbours that evaluates every pair term the pipeline built (the
/// optional ones compiled in or out once, so an absent term costs nothing). The pair terms are
/// those of core/pair_formulas.h, in the arithmetic `resolution.precision` names: "double" over
/// the Eigen state, "single" over float structure-of-arrays copies (core/float_passes.h) in the
/// widest SIMD build of the loop the CPU runs (AVX-512, AVX2, NEON) or the portable one. Integration,
/// the hull force and the gauges stay in double. In single precision this effect's PreForce
/// stage refreshes the fluid's float copy, which the Adami boundary effects after it read.
#include "core/float_passes.h"
#include "effects/effect.h"

namespace shelter {

/// Tait pressure from density (PreForce), then the fluid pair loop (Force): continuity
/// d rho_a/dt = sum_b m_b v_ab . grad_a W_ab and momentum d v_a/dt = -sum_b m_b (p_a + p_b) /
/// (rho_a rho_b) grad_a W_ab + g (Monaghan 1994, J. Comput. Phys. 110, 399; Monaghan 2005,
/// Rep. Prog. Phys. 68, Eqs. 2.13 and 4.1), over fluid and boundary neighbours.
class PressureWcsph : public Effect {
 public:
  /// precision: "single" or "double" (validated by the scene reader); build: the build of the
  /// float loop that single precision runs; hull_reaction: keep the hull's part of each fluid
  /// particle's acceleration (st.fluid_hull_acc), from which fluid_body_force sums the hull's load.
  explicit PressureWcsph(const std::string& precision, FloatBuild build = best_float_build(),
                         bool hull_reaction = false);
  std::string name() const override { return "pressure_wcsph"; }
  std::vector<StageAccess> access() const override;
  void bind_pair_terms(const PairTerms& terms) override;
  void run(Stage stage, SimState& st) override;

  /// Signature of one compiled variant of the pair loop.
  using PairLoop = void (*)(SimState&, const PairTerms&, const std::vector<double>& inv_rho,
                            const std::vector<double>& inv_rho_wall,
                            const std::vector<double>& inv_rho_body);

 private:
  bool single_ = false;
  FloatBuild build_;
  bool hull_reaction_ = false;
  PairTerms terms_;
  std::vector<double> inv_rho_, inv_rho_wall_, inv_rho_body_;  // 1 / rho of this step
  PairLoop loop_ = nullptr;
};

}  // namespace shelter
