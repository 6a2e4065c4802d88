#pragma once
/// A model-scale run's figures at the prototype's scale, by Froude similarity (Hughes 1993,
/// "Physical Models and Laboratory Techniques in Coastal Engineering", Sec. 2.3, Table 2.3):
/// with lambda the prototype's length over the model's and r = rho_p / rho_m the ratio of the
/// prototype's water to the model's, a length scales by lambda, an area by lambda^2, a volume
/// by lambda^3, a time and a speed by sqrt(lambda), a force by r lambda^3, an impulse by
/// r lambda^3.5, a momentum flux per width h u^2 by lambda^2, a line stiffness (N/m) by
/// r lambda^2; an acceleration, an angle and every normalised figure are the same at both.
#include <map>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace shelter {

/// What a quantity is, for its Froude scaling (prototype_metrics.cpp's table follows this order).
enum class Dimension { Length, Area, Volume, Time, Speed, Force, Impulse, MomentumFlux, Stiffness };

/// The prototype's value over the model's for `d`.
double froude_factor(Dimension d, const ModelScale& scale, double model_density);

/// The model's value of a prototype's `value` (the inverse of froude_factor).
double to_model(Dimension d, double value, const ModelScale& scale, double model_density);

/// The prototype's value of a model's `value`.
double to_prototype(Dimension d, double value, const ModelScale& scale, double model_density);

/// What a metric is by its name (force, time, ...), or nothing when it is the same at both
/// scales (an acceleration in g, an angle, a ratio, a count, a normalised figure).
std::optional<Dimension> metric_dimension(const std::string& name);

/// Adds each dimensional metric's prototype value as `full_<name>` in the prototype's units
/// (forces and tensions in kN, impulses in kN s; the rest in SI), and the scale itself as
/// `scale_lambda`.
void add_prototype_metrics(const ModelScale& scale, double model_density,
                           std::map<std::string, double>& metrics);

/// The name a metric's prototype value is stored under: "fx_max" -> "full_fx_max_kN",
/// "h2" -> "full_h2_m", "impact_start_s" -> "full_impact_start_s".
std::string prototype_metric_name(const std::string& name, Dimension d);

}  // namespace shelter
