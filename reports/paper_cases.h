#pragma once
/// The seed's cases (Ardianti et al. 2017): which of the seed's shelters, supports,
/// mooring types and bore heights a stored trial's resolved scene is, read from the scene
/// itself (hull dimensions and end shapes, support, layout, line stiffness and slack, column
/// height, dp), never from a study's name.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace shelter {

/// The line stiffness of the seed's elastic mooring (2.98 N/cm), N/m.
constexpr double kSeedElasticStiffness = 298.0;
/// The wire of the mooring-type comparison: 100 x the elastic stiffness, N/m.
constexpr double kSeedWireStiffness = 29800.0;

/// One of the seed's cases.
struct PaperCase {
  std::string shape;    ///< "rectangular", "trapezoid" or "streamline"
  std::string holding;  ///< "fixed", "4-point" (corners4) or "6-point" (corners4+sides2)
  std::string line;     ///< "elastic", "wire", "chain"; "" when fixed
  double column = 0;    ///< height of the water column (m): sets the bore height
  double dp = 0;        ///< fluid particle spacing (m)
};

/// True when both name the same case (lengths compared to 1e-6 m).
bool same_case(const PaperCase& a, const PaperCase& b);

/// The case of a resolved scene; empty when it is none of the seed's: another hull, a free
/// shelter, an explicit layout, a line that is neither elastic (298 N/m, no slack), wire
/// (29,800 N/m, no slack) nor chain-like (29,800 N/m, slack > 0).
std::optional<PaperCase> classify_paper_scene(const nlohmann::json& scene);

/// "rectangular 4-point elastic, column 0.200 m" (dp left out).
std::string case_label(const PaperCase& c);

}  // namespace shelter
