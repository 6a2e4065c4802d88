#pragma once
/// A scene's cost in seconds and memory before it runs: the size from scene_cost.h
/// (estimated particles x steps) times a rate fitted to the stored trials of this machine,
/// per cost class (scheme, precision, what holds the shelter) and thread count. The rate is
/// seconds per particle-step scaled by (h/dp / 1.3)^3, the neighbours each particle sees.
#include <map>
#include <string>
#include <vector>

#include "cost/scene_cost.h"
#include "scene/scene.h"

namespace shelter {

class StudyStore;

/// "wcsph/single/moored": the scheme, the precision and the shelter's support ("none").
std::string cost_class(const Scene& scene);

/// One finished run, measured: what the model is fitted to.
struct CostSample {
  std::string cost_class;         ///< cost_class of its scene
  int threads = 1;                ///< threads it ran on
  double work = 0;                ///< estimated particle-steps x (h/dp / 1.3)^3 of its scene
  double wall_s = 0;              ///< its measured wall time (s)
  double bytes_per_particle = 0;  ///< the solver's figure (0: not reported)
  std::string label;              ///< "study #n" or the scene's name, for reports
};

/// What a scene will cost, and on what the figure rests.
struct CostPrediction {
  CostEstimate size;     ///< particles, dt, steps, particle-steps
  double seconds = 0;    ///< predicted wall time (s)
  double memory_mb = 0;  ///< predicted memory: particles, grids and the effects' storage (MB)
  std::string basis;     ///< "fitted to 12 stored wcsph/single/fixed runs on 1 thread", ...
};

/// The fitted rates.
class CostModel {
 public:
  /// The built-in rate alone (no stored trials): the development machine's figure.
  CostModel() = default;
  /// Fits the median rate per (class, threads) and per class on one thread.
  explicit CostModel(const std::vector<CostSample>& samples);
  /// Predicts a validated scene's cost on `threads` threads.
  CostPrediction predict(const Scene& scene, int threads) const;
  /// Predicted seconds of `work` in `cost_class` on `threads` threads, and the basis.
  double seconds(const std::string& cost_class, int threads, double work, std::string* basis) const;
  /// Runs the model was fitted to.
  std::size_t samples() const { return samples_; }

 private:
  struct Rate {
    double seconds_per_work = 0;  // median over the samples
    double bytes_per_particle = 0;
    int count = 0;
  };
  std::map<std::pair<std::string, int>, Rate> by_threads_;  // (class, threads)
  std::map<std::string, Rate> one_thread_;                  // class, normalised to 1 thread
  std::size_t samples_ = 0;
};

/// Seconds per unit of work on one thread when nothing is stored, single precision, no shelter
/// or a fixed one: the median of the accuracy-cost study's 1-thread runs on the 2-core AMD EPYC
/// (Zen 5) development machine under load (docs/accuracy-cost.md: 2.55e-7 without a shelter,
/// 2.8e-7 fixed).
constexpr double kDefaultSecondsPerWork = 2.6e-7;
/// The same for a moored shelter (its rigid body and line sub-steps; 39 runs: 6.3e-7). A free
/// shelter, never measured apart, takes the moored rate.
constexpr double kDefaultMooredSecondsPerWork = 6.3e-7;
/// Double precision against single on the same runs (2.4x fixed, 1.9x dam break).
constexpr double kDefaultDoubleFactor = 2.1;
/// Built-in cost of an isph particle-step over a wcsph double one on the development machine,
/// with the step's neighbour lists and the single-precision solve: `paper_rect_fixed` (dp 0.02 m,
/// 561 steps) in 61.7 s on 2 threads gives 3.0, its quick preset (281 steps, fewer Poisson
/// iterations a solve) in 4.46 s gives 2.0 (2-core AMD EPYC, Zen 4, 2026-12-23). The seed
/// resolution's figure is taken, so that the long runs a study plans are not underestimated;
/// stored runs replace it. (It was 5 before those two changes.)
constexpr double kDefaultIsphFactor = 3.0;

/// The built-in rate of a cost class (seconds per unit of work on one thread).
double default_seconds_per_work(const std::string& cost_class);
/// Bytes per particle when nothing is stored (the solver's single-precision figure).
constexpr double kDefaultBytesPerParticle = 150;
/// The same for isph, whose neighbour lists and Poisson system dwarf the particles: 297 MB for
/// `paper_rect_fixed` (dp 0.02 m, the run's largest lists and system), 2,500 bytes for each of
/// the 118,759 particles the estimate counts (its quick preset: 1,560).
constexpr double kDefaultIsphBytesPerParticle = 2500;
/// The built-in bytes per particle of a cost class.
double default_bytes_per_particle(const std::string& cost_class);
/// Parallel efficiency assumed from 1 to N threads when no run on N threads is stored:
/// time(N) = time(1) / N^kThreadExponent (docs/performance.md: 2 threads 1.8x on small trials).
constexpr double kThreadExponent = 0.85;

/// The work of a scene: estimated particle-steps x (h/dp / 1.3)^3.
double cost_work(const Scene& scene, const CostEstimate& size);

/// Every complete trial of the store that ran (not a cache hit) with a summary, as a sample.
std::vector<CostSample> stored_cost_samples(StudyStore& store);

/// How far the model's predictions were off: each sample predicted by a model fitted to all
/// the others (leave one out), as predicted / measured.
struct CostModelCheck {
  int predicted = 0;        ///< samples with another of their class to be fitted from
  double median_ratio = 0;  ///< median of predicted / measured
  double worst_ratio = 0;   ///< the ratio furthest from 1 (in log terms)
  double within_2x = 0;     ///< share of predictions within a factor 2
};

/// Leave-one-out check of the model on the samples.
CostModelCheck check_cost_model(const std::vector<CostSample>& samples);

}  // namespace shelter
