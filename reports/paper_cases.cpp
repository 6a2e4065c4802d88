#include "reports/paper_cases.h"

#include <cmath>
#include <cstdio>

namespace shelter {

using nlohmann::json;

namespace {

constexpr double kLengthTol = 1e-6;  // m; the seed's dimensions are given to 1 mm

/// A hull of the seed (Fig. 6): L x B x d and the length fraction and exponent of its ends.
struct SeedHull {
  const char* shape;
  double length, breadth, height, end_length, end_exponent;
};

constexpr SeedHull kSeedHulls[] = {
    {"rectangular", 0.497, 0.14, 0.049, 0.0, 1.0},
    {"trapezoid", 0.497, 0.14, 0.049, 0.2, 1.0},
    {"streamline", 0.56, 0.14, 0.05, 0.25, 2.0},
};

bool near(double a, double b, double tol) {
  return std::abs(a - b) <= tol;
}

double number_at(const json& j, const char* pointer, double fallback) {
  const json::json_pointer p(pointer);
  return j.contains(p) && j[p].is_number() ? j[p].get<double>() : fallback;
}

bool end_matches(const json& end, const SeedHull& h) {
  const double length = number_at(end, "/length", -1), exponent = number_at(end, "/exponent", -1);
  if (h.end_length == 0) return near(length, 0, kLengthTol);  // a vertical face: no exponent
  return near(length, h.end_length, kLengthTol) && near(exponent, h.end_exponent, 1e-6);
}

std::optional<std::string> seed_shape(const json& hull) {
  for (const auto& h : kSeedHulls)
    if (near(number_at(hull, "/length", -1), h.length, kLengthTol) &&
        near(number_at(hull, "/breadth", -1), h.breadth, kLengthTol) &&
        near(number_at(hull, "/height", -1), h.height, kLengthTol) &&
        number_at(hull, "/plan_rounding", 0) == 0 && hull.contains("bow") &&
        hull.contains("stern") && end_matches(hull["bow"], h) && end_matches(hull["stern"], h))
      return h.shape;
  return std::nullopt;
}

std::optional<std::string> line_type(const json& mooring) {
  const double k = number_at(mooring, "/stiffness", -1);
  const double slack = number_at(mooring, "/slack", 0);
  if (near(k, kSeedElasticStiffness, 1e-6 * kSeedElasticStiffness) && slack == 0) return "elastic";
  if (!near(k, kSeedWireStiffness, 1e-6 * kSeedWireStiffness)) return std::nullopt;
  if (slack == 0) return "wire";
  if (slack > 0) return "chain";
  return std::nullopt;  // a pretensioned wire is none of the seed's
}

}  // namespace

bool same_case(const PaperCase& a, const PaperCase& b) {
  return a.shape == b.shape && a.holding == b.holding && a.line == b.line &&
         near(a.column, b.column, kLengthTol) && near(a.dp, b.dp, 1e-9);
}

std::optional<PaperCase> classify_paper_scene(const json& scene) {
  if (!scene.is_object() || !scene.contains("shelter") || !scene["shelter"].contains("hull"))
    return std::nullopt;
  const json& shelter = scene["shelter"];
  PaperCase c;
  const auto shape = seed_shape(shelter["hull"]);
  if (!shape) return std::nullopt;
  c.shape = *shape;
  const std::string support = shelter.value("support", std::string("fixed"));
  if (support == "fixed") {
    c.holding = "fixed";
  } else if (support == "moored" && scene.contains("mooring")) {
    const json& m = scene["mooring"];
    const std::string layout = m.value("layout", std::string());
    if (layout == "corners4")
      c.holding = "4-point";
    else if (layout == "corners4+sides2")
      c.holding = "6-point";
    else
      return std::nullopt;
    const auto line = line_type(m);
    if (!line) return std::nullopt;
    c.line = *line;
  } else {
    return std::nullopt;  // a free shelter is no seed case
  }
  const json::json_pointer columns("/fluid/columns");
  if (!scene.contains(columns) || !scene[columns].is_array() || scene[columns].empty())
    return std::nullopt;
  const json& col = scene[columns][0];
  c.column = number_at(col, "/max/2", 0) - number_at(col, "/min/2", 0);
  c.dp = number_at(scene, "/resolution/dp", 0);
  if (!(c.column > 0) || !(c.dp > 0)) return std::nullopt;
  return c;
}

std::string case_label(const PaperCase& c) {
  char column[48];
  std::snprintf(column, sizeof(column), ", column %.3f m", c.column);
  return c.shape + " " + c.holding + (c.line.empty() ? "" : " " + c.line) + column;
}

}  // namespace shelter
