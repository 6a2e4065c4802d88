#pragma once
/// The design codes' tsunami loads on the shelter, from the bore the toe gauge measured (its
/// depth h and its largest momentum flux (h u^2)max before the impact), beside which the
/// simulated load is read. Every load is at the scale of the scene; a structure on the ground
/// (keel at z = 0), of width B normal to the flow and height H, closed.
///
/// - ASCE/SEI 7-22, Chapter 6 (Tsunami Loads and Effects), with rho_s = k_s rho, k_s = 1.1 for
///   the sediment the flow carries (Sec. 6.8.4), and the importance factor I_tsu = 1 (the load
///   before the risk category's factor: Table 6.8-1 gives 1.25 for a vertical evacuation
///   refuge):
///   - overall drag, Sec. 6.10.2.1, Eq. 6.10-1: F_dx = 1/2 rho_s I_tsu C_d C_cx B (h u^2)max,
///     C_cx = 1 (a closed structure), C_d from Table 6.10-1 by the ratio of the width to the
///     wetted height B / h_sx (linear between the rows, as the table permits);
///   - the bore's impulsive load on a wall struck by a bore: 1.5 times the drag (Sec. 6.10.2.3
///     in the 2016 edition's numbering, the factor FEMA P-646 gives as Eq. 6-7);
///   - buoyancy, Sec. 6.9.1, Eq. 6.9-1 (rho_s g V_w, V_w the closed volume below the
///     inundation depth), and the unbalanced lateral hydrostatic force, Sec. 6.9.2, Eq. 6.9-2
///     (the pressure rho_s g (h - z) over the wetted front: 1/2 rho_s g B h^2 when H >= h).
///   The clause numbers are the 2016 edition's, which the 2022 edition keeps for these loads;
///   the standard's text is not in this repository (docs/features.md says what was checked).
/// - FEMA P-646 (2012, "Guidelines for Design of Structures for Vertical Evacuation from
///   Tsunamis"), Sec. 6.5: hydrodynamic force Eq. 6-5, F_d = 1/2 rho_s C_d B (h u^2)max with
///   C_d = 2 and rho_s = 1.1 rho, and the impulsive (surge) force of a bore Eq. 6-7, 1.5 F_d.
/// - The Japanese guideline (Cabinet Office 2005; MLIT 2011 interim guideline, "Technical
///   Notice 2570"): q(z) = rho g (a h - z) over the front up to min(a h, H), a = 3 with no
///   sheltering, 2 or 1.5 where the interim guideline allows it (farther than 500 m from the
///   shore, or behind a breakwater): F = rho g B (a h z_t - z_t^2 / 2), z_t = min(a h, H).
#include <map>
#include <string>

namespace shelter {

/// What a code's load is computed from (SI units, the scene's scale).
struct CodeLoadInputs {
  double rho = 1000;      ///< the fluid's density (kg/m^3)
  double g = 9.81;        ///< gravity (m/s^2)
  double width = 0;       ///< B, the structure's width normal to the flow (m)
  double height = 0;      ///< H, the structure's height above the ground (m)
  double h = 0;           ///< the inundation depth at the structure (m): the toe gauge's h2
  double hu2_max = 0;     ///< (h u^2)max of the incident flow (m^3/s^2)
  double wet_volume = 0;  ///< the structure's closed volume below z = h (m^3)
};

/// The codes' loads (N) and the coefficients they used.
struct CodeLoads {
  double asce7_cd = 0;           ///< C_d from ASCE 7 Table 6.10-1
  double asce7_drag = 0;         ///< ASCE 7 Eq. 6.10-1
  double asce7_bore = 0;         ///< 1.5 x the drag, on a wall a bore strikes
  double asce7_hydrostatic = 0;  ///< ASCE 7 Eq. 6.9-2 over the wetted front
  double asce7_buoyancy = 0;     ///< ASCE 7 Eq. 6.9-1
  double fema_drag = 0;          ///< FEMA P-646 Eq. 6-5
  double fema_surge = 0;         ///< FEMA P-646 Eq. 6-7
  double japan_a3 = 0;           ///< q(z) with a = 3, integrated over the front
  double japan_a2 = 0;           ///< a = 2
  double japan_a15 = 0;          ///< a = 1.5
};

/// The sediment factor k_s on the fluid's density (ASCE 7-22 Sec. 6.8.4; FEMA P-646's 1100
/// kg/m^3 against fresh water's 1000).
inline constexpr double kCodeSedimentFactor = 1.1;
/// The bore's impulsive load over the drag (FEMA P-646 Eq. 6-7; ASCE 7 on walls).
inline constexpr double kCodeBoreFactor = 1.5;
/// FEMA P-646's drag coefficient for a building (Sec. 6.5.6).
inline constexpr double kFemaDragCoefficient = 2.0;

/// C_d of ASCE 7-22 Table 6.10-1 for a width-to-height ratio B / h_sx: 1.25 up to 12, then
/// 1.3 (16), 1.4 (26), 1.5 (39), 1.75 (65), 1.8 (110), 2.0 from 200, linear between the rows.
double asce7_drag_coefficient(double width_to_height);

/// The force of the Japanese guideline's pressure rho g (a h - z) on a front of width B and
/// height H: rho g B (a h z_t - z_t^2 / 2), z_t = min(a h, H).
double japan_guideline_force(double a, double rho, double g, double width, double h, double height);

/// Every code's load for `in`; all zero when the structure stays dry (h <= 0).
CodeLoads code_loads(const CodeLoadInputs& in);

/// Adds `code_*_N`, `code_asce7_cd` and the simulated peak's ratios `fx_max_to_code_*` to the
/// horizontal design loads (ASCE 7 drag and bore, FEMA P-646 drag and surge, Japan a = 3; when
/// fx_max > 0 and the code's load is) to `metrics`.
void add_code_load_metrics(const CodeLoads& loads, double fx_max,
                           std::map<std::string, double>& metrics);

}  // namespace shelter
