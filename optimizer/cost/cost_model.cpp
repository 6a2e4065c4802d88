#include "cost/cost_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene/scene_json.h"
#include "store/sqlite_db.h"
#include "store/study_store.h"
#include "study/scene_resolution.h"

namespace shelter {

using nlohmann::json;

namespace {

/// Newest stored runs the model is fitted to (enough for any machine's drift, cheap to read).
constexpr int kMaxSamples = 2000;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double thread_speedup(int threads) {
  return std::pow(std::max(1, threads), kThreadExponent);
}

std::string support_name(const Scene& s) {
  if (!s.shelter) return "none";
  switch (s.shelter->support) {
    case Support::Fixed:
      return "fixed";
    case Support::Free:
      return "free";
    case Support::Moored:
      return "moored";
  }
  return "none";
}

std::string runs_text(int n, const std::string& cls, const std::string& threads) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "fitted to %d stored %s run%s on %s", n, cls.c_str(),
                n == 1 ? "" : "s", threads.c_str());
  return buf;
}

}  // namespace

double default_seconds_per_work(const std::string& cls) {
  const bool body = cls.find("/moored") != std::string::npos || cls.find("/free") != std::string::npos;
  const double rate = body ? kDefaultMooredSecondsPerWork : kDefaultSecondsPerWork;
  const double precision = cls.find("/double/") != std::string::npos ? rate * kDefaultDoubleFactor : rate;
  return cls.rfind("isph/", 0) == 0 ? precision * kDefaultIsphFactor : precision;
}

double default_bytes_per_particle(const std::string& cls) {
  return cls.rfind("isph/", 0) == 0 ? kDefaultIsphBytesPerParticle : kDefaultBytesPerParticle;
}

std::string cost_class(const Scene& scene) {
  return scene.fluid.scheme + "/" + scene.resolution.precision + "/" + support_name(scene);
}

double cost_work(const Scene& scene, const CostEstimate& size) {
  return size.cost * std::pow(scene.resolution.h_over_dp / 1.3, 3);
}

CostModel::CostModel(const std::vector<CostSample>& samples) {
  std::map<std::pair<std::string, int>, std::vector<double>> rates, bytes;
  std::map<std::string, std::vector<double>> rates1, bytes1;
  for (const auto& s : samples) {
    if (!(s.work > 0) || !(s.wall_s > 0)) continue;
    ++samples_;
    const double r = s.wall_s / s.work;
    rates[{s.cost_class, s.threads}].push_back(r);
    rates1[s.cost_class].push_back(r * thread_speedup(s.threads));
    if (s.bytes_per_particle > 0) {
      bytes[{s.cost_class, s.threads}].push_back(s.bytes_per_particle);
      bytes1[s.cost_class].push_back(s.bytes_per_particle);
    }
  }
  for (const auto& [k, v] : rates)
    by_threads_[k] = {median(v), median(bytes[k]), static_cast<int>(v.size())};
  for (const auto& [k, v] : rates1)
    one_thread_[k] = {median(v), median(bytes1[k]), static_cast<int>(v.size())};
}

double CostModel::seconds(const std::string& cls, int threads, double work,
                          std::string* basis) const {
  threads = std::max(1, threads);
  if (const auto it = by_threads_.find({cls, threads}); it != by_threads_.end()) {
    if (basis)
      *basis = runs_text(it->second.count, cls,
                         std::to_string(threads) + " thread" + (threads == 1 ? "" : "s"));
    return work * it->second.seconds_per_work;
  }
  if (const auto it = one_thread_.find(cls); it != one_thread_.end()) {
    if (basis)
      *basis = runs_text(it->second.count, cls, "other thread counts") + ", scaled to " +
               std::to_string(threads) + " as N^0.85";
    return work * it->second.seconds_per_work / thread_speedup(threads);
  }
  if (basis)
    *basis = "the built-in rate of the development machine (no stored " + cls +
             " run to fit: pass --db with a store of this machine's runs)";
  return work * default_seconds_per_work(cls) / thread_speedup(threads);
}

CostPrediction CostModel::predict(const Scene& scene, int threads) const {
  CostPrediction p;
  p.size = estimate_cost(scene);
  const std::string cls = cost_class(scene);
  p.seconds = seconds(cls, threads, cost_work(scene, p.size), &p.basis);
  double bytes = default_bytes_per_particle(cls);
  if (const auto it = one_thread_.find(cls);
      it != one_thread_.end() && it->second.bytes_per_particle > 0)
    bytes = it->second.bytes_per_particle;
  p.memory_mb = bytes * p.size.particles / 1e6;
  return p;
}

std::vector<CostSample> stored_cost_samples(StudyStore& store) {
  std::vector<CostSample> out;
  SqliteStmt q(store.db(),
               "SELECT t.scene_json, t.summary_json, s.name, t.number FROM trials t JOIN studies s "
               "ON s.id = t.study_id WHERE t.status = 'complete' AND t.cache_hit = 0 AND "
               "t.summary_json IS NOT NULL ORDER BY t.finished_at DESC LIMIT ?");
  q.bind(1, static_cast<std::int64_t>(kMaxSamples));
  while (q.step()) {
    const json summary = json::parse(q.text(1), nullptr, false);
    const json scene_doc = json::parse(q.text(0), nullptr, false);
    if (summary.is_discarded() || scene_doc.is_discarded()) continue;
    try {
      const Scene scene = stored_scene(scene_doc);
      CostSample s;
      s.cost_class = cost_class(scene);
      s.threads = summary.value("threads", 1);
      s.work = cost_work(scene, estimate_cost(scene));
      s.wall_s = summary.value("wall_s", 0.0);
      s.bytes_per_particle =
          summary.value("numerics", json::object()).value("bytes_per_particle", 0.0);
      s.label = q.text(2) + " #" + std::to_string(q.integer(3));
      out.push_back(std::move(s));
    } catch (const std::exception&) {
      continue;  // a scene this version no longer reads: not a sample of this code's speed
    }
  }
  return out;
}

CostModelCheck check_cost_model(const std::vector<CostSample>& samples) {
  CostModelCheck c;
  std::vector<double> ratios;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const CostSample& s = samples[i];
    if (!(s.work > 0) || !(s.wall_s > 0)) continue;
    std::vector<CostSample> others;
    bool same_class = false;
    for (std::size_t j = 0; j < samples.size(); ++j)
      if (j != i) {
        others.push_back(samples[j]);
        same_class = same_class || samples[j].cost_class == s.cost_class;
      }
    if (!same_class) continue;
    const CostModel m(others);
    ratios.push_back(m.seconds(s.cost_class, s.threads, s.work, nullptr) / s.wall_s);
  }
  c.predicted = static_cast<int>(ratios.size());
  if (ratios.empty()) return c;
  c.median_ratio = median(ratios);
  c.worst_ratio = ratios.front();
  int within = 0;
  for (double r : ratios) {
    if (std::abs(std::log(r)) > std::abs(std::log(c.worst_ratio))) c.worst_ratio = r;
    within += (r >= 0.5 && r <= 2.0) ? 1 : 0;
  }
  c.within_2x = static_cast<double>(within) / ratios.size();
  return c;
}

}  // namespace shelter
