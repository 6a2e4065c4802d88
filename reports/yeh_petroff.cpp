#include "reports/yeh_petroff.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/series_signal.h"
#include "reports/series_lookup.h"

namespace shelter {

namespace {

constexpr double kPlateauFrom = 0.5, kPlateauTo = 0.7;  // s, on the measurement's clock
constexpr double kRiseShare = 0.25;                     // of the measured peak
constexpr double kArrivalSpeed = 1.0;                   // m/s at the probe

double highest(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

/// First time v reaches `level` (the earliest of the band's traces), or NaN.
double first_reaching(const TimedSeries& s, double level) {
  double first = std::nan("");
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.v[i] >= level && !(s.t[i] >= first)) first = s.t[i];
  return first;
}

}  // namespace

TimedSeries read_timed_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  TimedSeries s;
  std::string line;
  bool header = true;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::istringstream row(line);
    double t = 0, v = 0;
    char comma = 0;
    if (!(row >> t >> comma >> v) || comma != ',' || !std::isfinite(t) || !std::isfinite(v))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not a time,value row");
    s.t.push_back(t);
    s.v.push_back(v);
  }
  if (s.t.empty()) throw std::runtime_error(path + ": no rows");
  return s;
}

YehPetroffComparison compare_with_yeh_petroff(const std::vector<double>& t,
                                              const std::vector<double>& fx,
                                              const std::vector<double>& u,
                                              const YehPetroffMeasurement& measured) {
  if (t.size() != fx.size() || t.size() != u.size())
    throw std::invalid_argument("t, fx and u must have one sample each per output time");
  YehPetroffComparison c;
  c.peak_measured = highest(measured.force.v);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < measured.force.t.size(); ++i)
    if (measured.force.t[i] >= kPlateauFrom && measured.force.t[i] <= kPlateauTo) {
      sum += measured.force.v[i];
      ++n;
    }
  c.plateau_measured = n > 0 ? sum / n : std::nan("");
  c.rise_measured_s = first_reaching(measured.force, kRiseShare * c.peak_measured);

  const TimedSeries run_force{t, fx};
  c.rise_s = first_reaching(run_force, kRiseShare * c.peak_measured);
  if (!std::isfinite(c.rise_s))
    throw std::invalid_argument("fx: the run's force never reaches a quarter of the measured peak");
  c.offset_s = c.rise_s - c.rise_measured_s;
  if (t.empty() || t.back() < kPlateauTo + c.offset_s)
    throw std::invalid_argument("t: the run ends before the plateau window (0.5-0.7 s measured)");
  c.peak_raw = highest(fx);
  c.peak_10ms = highest(moving_average(t, fx, 0.010));
  c.peak_20ms = highest(moving_average(t, fx, 0.020));
  sum = 0;
  n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= kPlateauFrom + c.offset_s && t[i] <= kPlateauTo + c.offset_s) {
      sum += fx[i];
      ++n;
    }
  c.plateau = sum / n;

  c.arrival_s = first_reaching(TimedSeries{t, u}, kArrivalSpeed);
  if (!std::isfinite(c.arrival_s))
    throw std::invalid_argument("u: the run's probe velocity never reaches 1 m/s");
  double err2 = 0, ref2 = 0;
  for (std::size_t i = 0; i < measured.velocity.t.size(); ++i) {
    double run = 0;
    if (!interpolate(t, u, measured.velocity.t[i] + c.arrival_s, run)) continue;
    err2 += (run - measured.velocity.v[i]) * (run - measured.velocity.v[i]);
    ref2 += measured.velocity.v[i] * measured.velocity.v[i];
    ++c.velocity_points;
  }
  c.velocity_rms = ref2 > 0 ? std::sqrt(err2 / ref2) : std::nan("");
  return c;
}

}  // namespace shelter
