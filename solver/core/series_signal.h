#pragma once
/// Reading the sampled series back for metrics: one column, and the centred moving average
/// through which peaks are read (a dynamometer or accelerometer of finite response sees it).
#include <string>
#include <vector>

#include "core/sim_state.h"

namespace shelter {

/// The named column of the run's series so far (empty when there is none).
std::vector<double> series_column(const SimState& st, const std::string& name);

/// Centred moving average of v(t) over a window of `width` seconds (uneven samples allowed).
std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& v, double width);

}  // namespace shelter
