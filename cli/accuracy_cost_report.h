#pragma once
/// `shelter report accuracy-cost`: the accuracy-cost study as a table in the terminal, and as
/// CSV for scripts (scripts/plot_accuracy_cost draws the chart of error against wall time).
#include <string>

#include "reports/accuracy_cost.h"

namespace shelter::cli {

/// Prints the trials per case with their cost and errors, the references, the Pareto fronts
/// and the cheapest setting for screening, a search and a final answer.
void print_accuracy_cost(const AccuracyCostReport& r, const std::string& db);

/// Prints the CSV (`--csv`): a header, then one row per case, measure and trial of the case, in
/// the report's case and measure order and grid order, with the trial's cost, its error in the
/// measure and whether it is on the measure's Pareto front.
void print_accuracy_cost_csv(const AccuracyCostReport& r);

}  // namespace shelter::cli
