#include "effects/body/design_code_loads.h"

#include <algorithm>
#include <iterator>

namespace shelter {

double asce7_drag_coefficient(double width_to_height) {
  // ASCE 7-22 Table 6.10-1: B / h_sx against C_d.
  static constexpr double kRatio[] = {12, 16, 26, 39, 65, 110, 200};
  static constexpr double kCd[] = {1.25, 1.3, 1.4, 1.5, 1.75, 1.8, 2.0};
  constexpr std::size_t n = std::size(kRatio);
  if (!(width_to_height > kRatio[0])) return kCd[0];
  for (std::size_t i = 1; i < n; ++i)
    if (width_to_height <= kRatio[i]) {
      const double f = (width_to_height - kRatio[i - 1]) / (kRatio[i] - kRatio[i - 1]);
      return kCd[i - 1] + f * (kCd[i] - kCd[i - 1]);
    }
  return kCd[n - 1];
}

double japan_guideline_force(double a, double rho, double g, double width, double h,
                             double height) {
  if (!(h > 0) || !(height > 0)) return 0;
  const double top = std::min(a * h, height);
  return rho * g * width * (a * h * top - 0.5 * top * top);
}

CodeLoads code_loads(const CodeLoadInputs& in) {
  CodeLoads out;
  if (!(in.h > 0) || !(in.width > 0) || !(in.height > 0)) return out;
  const double rho_s = kCodeSedimentFactor * in.rho;
  const double hu2 = std::max(in.hu2_max, 0.0);
  // The wetted height of the front: the story the flow loads (h_sx of Table 6.10-1).
  const double wet_height = std::min(in.h, in.height);
  out.asce7_cd = asce7_drag_coefficient(in.width / wet_height);
  const double c_cx = 1.0, i_tsu = 1.0;
  out.asce7_drag = 0.5 * rho_s * i_tsu * out.asce7_cd * c_cx * in.width * hu2;
  out.asce7_bore = kCodeBoreFactor * out.asce7_drag;
  // rho_s g (h - z) from z = 0 to the top of the wetted front (a = 1 of the same integral).
  out.asce7_hydrostatic = japan_guideline_force(1.0, rho_s, in.g, in.width, in.h, in.height);
  out.asce7_buoyancy = rho_s * in.g * std::max(in.wet_volume, 0.0);
  out.fema_drag = 0.5 * rho_s * kFemaDragCoefficient * in.width * hu2;
  out.fema_surge = kCodeBoreFactor * out.fema_drag;
  out.japan_a3 = japan_guideline_force(3.0, in.rho, in.g, in.width, in.h, in.height);
  out.japan_a2 = japan_guideline_force(2.0, in.rho, in.g, in.width, in.h, in.height);
  out.japan_a15 = japan_guideline_force(1.5, in.rho, in.g, in.width, in.h, in.height);
  return out;
}

void add_code_load_metrics(const CodeLoads& loads, double fx_max,
                           std::map<std::string, double>& metrics) {
  metrics["code_asce7_cd"] = loads.asce7_cd;
  const std::pair<const char*, double> named[] = {{"asce7_drag", loads.asce7_drag},
                                                  {"asce7_bore", loads.asce7_bore},
                                                  {"asce7_hydrostatic", loads.asce7_hydrostatic},
                                                  {"asce7_buoyancy", loads.asce7_buoyancy},
                                                  {"fema_p646_drag", loads.fema_drag},
                                                  {"fema_p646_surge", loads.fema_surge},
                                                  {"japan_a3", loads.japan_a3},
                                                  {"japan_a2", loads.japan_a2},
                                                  {"japan_a15", loads.japan_a15}};
  for (const auto& [name, value] : named) {
    metrics[std::string("code_") + name + "_N"] = value;
  }
  // The simulated peak over each code's horizontal design load on the whole structure.
  const std::pair<const char*, double> design[] = {{"asce7_drag", loads.asce7_drag},
                                                   {"asce7_bore", loads.asce7_bore},
                                                   {"fema_p646_drag", loads.fema_drag},
                                                   {"fema_p646_surge", loads.fema_surge},
                                                   {"japan_a3", loads.japan_a3}};
  for (const auto& [name, value] : design) {
    if (fx_max > 0 && value > 0) metrics[std::string("fx_max_to_code_") + name] = fx_max / value;
  }
}

}  // namespace shelter
