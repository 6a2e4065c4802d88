#pragma once
/// An optimisation's scenarios: named sets of scene overrides (design tsunamis, the seed's two
/// bores) that every design is evaluated on, one trial each, and how the objective and the
/// constraints aggregate over them, so that a design is judged by every tsunami in its range.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/scene_error.h"
#include "scene/scene_json.h"

namespace shelter {

/// One scenario: a name and the overrides that make it.
struct Scenario {
  std::string name;                 ///< unique within the study; stored in each trial's params
  std::vector<Override> overrides;  ///< applied after the study's overrides and the design's
};

/// How a design's scenarios make one evaluation.
struct ScenarioAggregate {
  /// "max": each objective metric's worst case (its largest, or its smallest for a term of
  /// negative weight); "mean": its mean; "weights": its mean under the scenarios' weights.
  /// Constraints always take the worst case: a design must hold in every scenario.
  std::string kind = "max";
  std::map<std::string, double> weights;  ///< "weights": by scenario name, normalised to 1
};

/// Reads the optional `scenarios` list and `aggregate` of an optimisation study (problems under
/// /scenarios and /aggregate).
void read_scenarios(const nlohmann::json& doc, std::vector<InputProblem>& problems,
                    std::vector<Scenario>& scenarios, ScenarioAggregate& aggregate);

}  // namespace shelter
