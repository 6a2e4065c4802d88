#pragma once
/// `shelter report accuracy-cost`: the accuracy-cost study as a table in the terminal and as a
/// log-log chart of error against wall time (gnuplot, PNG), one panel per case and measure.
#include <string>

#include "reports/accuracy_cost.h"

namespace shelter::cli {

/// Prints the trials per case with their cost and errors, the references, the Pareto fronts
/// and the cheapest setting for screening, a search and a final answer.
void print_accuracy_cost(const AccuracyCostReport& r, const std::string& db);

/// Writes the chart to `png` through gnuplot (one line per knob through its base point, the
/// Pareto front dashed); returns "" or the reason it could not.
std::string write_accuracy_cost_chart(const AccuracyCostReport& r, const std::string& png);

}  // namespace shelter::cli
