#pragma once
/// Yeh & Petroff's dam-break bore on a square column, as measured (University of Washington;
/// Raad & Bidoae 2005, J. Comput. Phys. 203, 668-699, Fig. 17 the bore's velocity 0.026 m above
/// the bed at x = 0.814 m, Fig. 18 the column's horizontal force), and a simulated run's
/// distance from it. The figures were digitised from several traces, so the measurement is a
/// band: it is compared by its impact peak, its plateau's mean, its first rise and its shape.
#include <string>
#include <vector>

namespace shelter {

/// A measured or simulated series: samples v at times t (times may repeat in a band).
struct TimedSeries {
  std::vector<double> t;  ///< s
  std::vector<double> v;  ///< the quantity
};

/// The measurement: the force's origin is near the gate's opening but not certain; the
/// velocity's origin is the bore's arrival at the probe.
struct YehPetroffMeasurement {
  TimedSeries force;     ///< net horizontal force on the column (N)
  TimedSeries velocity;  ///< streamwise velocity at the probe (m/s)
};

/// How a run compares with the measurement. Times of the run are mapped onto the force's time
/// axis by the offset that puts the run's first rise on the measured one.
struct YehPetroffComparison {
  double peak_measured = 0;     ///< the band's highest force (N)
  double peak_raw = 0;          ///< the run's highest force sample (N)
  double peak_10ms = 0;         ///< the run's peak through a centred 10 ms moving average (N)
  double peak_20ms = 0;         ///< through a 20 ms moving average (N)
  double plateau_measured = 0;  ///< the band's mean force over 0.5-0.7 s (N)
  double plateau = 0;           ///< the run's mean force over the same window, offset applied (N)
  double rise_measured_s = 0;   ///< first time the band reaches a quarter of its peak (s)
  double rise_s = 0;            ///< first time the run does (its own clock, s)
  double offset_s = 0;          ///< rise_s - rise_measured_s: the run's clock minus the band's
  double arrival_s = 0;     ///< first time the run's probe velocity reaches 1 m/s (its clock, s)
  double velocity_rms = 0;  ///< RMS of (u_run - u_measured) over the band's samples after the
                            ///< arrival, run aligned by arrival_s, over the RMS of u_measured
  int velocity_points = 0;  ///< measured samples compared
};

/// Reads a digitised series (CSV: '#' comment lines, a header, then time,value rows); throws
/// std::runtime_error naming the file and the line that does not parse.
TimedSeries read_timed_csv(const std::string& path);

/// Compares a run's force fx(t) on the column and its probe velocity u(t) (both sampled at the
/// run's output times t) with the measurement. Throws std::invalid_argument naming what is
/// missing when the run never rises to a quarter of the measured peak, never reaches 1 m/s at
/// the probe, or ends before the plateau window.
YehPetroffComparison compare_with_yeh_petroff(const std::vector<double>& t,
                                              const std::vector<double>& fx,
                                              const std::vector<double>& u,
                                              const YehPetroffMeasurement& measured);

}  // namespace shelter
