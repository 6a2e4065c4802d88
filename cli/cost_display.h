#pragma once
/// The cost model as the CLI shows it: fitted to a store when one is given (`--db`), the
/// predictions of `--estimate`, and `shelter report cost-model`.
#include <CLI/CLI.hpp>
#include <string>

#include "cost/cost_model.h"

namespace shelter::cli {

/// The model fitted to the runs stored in `db`; the built-in rate when `db` is "" or absent.
CostModel cost_model_for(const std::string& db);

/// Prints one scene's prediction: particles, steps, memory, wall time and its basis.
void print_prediction(const CostPrediction& p, int threads);

/// "1.2e+05 particle-steps"-free wall time words: "about 3 min 05 s".
std::string predicted_text(double seconds);

/// The `--estimate` flag of a study command (sweep, optimize), `estimate_help` saying what it
/// prints, and `--json`, which needs it and prints the prediction as the API's estimate does.
void add_estimate_flags(CLI::App& cmd, bool& estimate, bool& json,
                        const std::string& estimate_help);

/// `shelter report cost-model --db FILE`: the fitted rates per class and how far the model's
/// predictions were off on the stored runs (leave one out); returns the exit code.
int report_cost_model(const std::string& db);

}  // namespace shelter::cli
