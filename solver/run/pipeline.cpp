#include "run/pipeline.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "run/effect_order.h"

namespace shelter {

namespace {

/// Why a fused effect is not built: none of its hosts is.
std::string no_host_reason(const std::vector<std::string>& hosts) {
  std::string names;
  for (std::size_t k = 0; k < hosts.size(); ++k)
    names += (k == 0 ? "" : k + 1 == hosts.size() ? " or " : ", ") + hosts[k];
  return "evaluated inside the loop of " + names +
         (hosts.size() > 1 ? ", none of which this scene builds"
                           : ", which this scene does not build");
}

}  // namespace

Pipeline::Pipeline(const RunContext& context) : Pipeline(context, effect_registry()) {}

Pipeline::Pipeline(const RunContext& context, const std::vector<EffectEntry>& registry) {
  std::vector<std::pair<std::size_t, SkippedEffect>> skipped;  // by registry row
  std::vector<std::pair<std::size_t, std::unique_ptr<Effect>>> made;
  for (std::size_t row = 0; row < registry.size(); ++row) {
    const EffectEntry& entry = registry[row];
    Need need = entry.needed(context);
    if (!need.needed)
      skipped.push_back({row, {entry.name, need.reason}});
    else
      made.emplace_back(row, entry.make(context));
  }
  std::set<std::string> standalone;  // effects that run on their own: the possible hosts
  for (const auto& [row, e] : made)
    if (e->hosts().empty()) standalone.insert(e->name());
  for (auto& [row, e] : made) {
    const std::vector<std::string> hosts = e->hosts();
    std::string host;
    for (const auto& h : hosts)
      if (host.empty() && standalone.count(h)) host = h;
    if (!hosts.empty() && host.empty()) {
      skipped.push_back({row, {e->name(), no_host_reason(hosts)}});
      continue;
    }
    hosts_.push_back(host);
    effects_.push_back(std::move(e));
  }
  std::stable_sort(skipped.begin(), skipped.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& s : skipped) skipped_.push_back(std::move(s.second));
  seconds_.assign(effects_.size(), 0.0);
  PairTerms terms;
  for (const auto& e : effects_) e->add_pair_terms(terms);
  for (const auto& e : effects_) e->bind_pair_terms(terms);
  std::vector<Effect*> all;
  for (const auto& e : effects_) all.push_back(e.get());
  for (const auto& e : effects_) e->connect(all);
  // Declarations may depend on the pair terms bound above (no slip, a body in the loop).
  by_stage_ = order_effects(std::vector<const Effect*>(all.begin(), all.end()));
}

void Pipeline::init(SimState& st) {
  for (std::size_t i : by_stage_[phase_index(kStageInit)]) effects_[i]->init(st);
}

void Pipeline::run(Stage stage, SimState& st) {
  if (stage == kStageInit) throw std::logic_error("init runs through Pipeline::init");
  for (std::size_t i : by_stage_[phase_index(stage)]) {
    const auto t0 = std::chrono::steady_clock::now();
    effects_[i]->run(stage, st);
    seconds_[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

void Pipeline::finish(SimState& st) {
  for (auto& e : effects_) e->finish(st);
}

void Pipeline::add_metrics(const SimState& st, std::map<std::string, double>& metrics) const {
  for (const auto& e : effects_) e->add_metrics(st, metrics);
}

std::size_t Pipeline::bytes_held() const {
  std::size_t total = 0;
  for (const auto& e : effects_) total += e->bytes_held();
  return total;
}

std::vector<std::string> Pipeline::names() const {
  std::vector<std::string> out;
  for (const auto& e : effects_) out.push_back(e->name());
  return out;
}

std::vector<std::string> Pipeline::order(Stage stage) const {
  std::vector<std::string> out;
  for (std::size_t i : by_stage_[phase_index(stage)]) out.push_back(effects_[i]->name());
  return out;
}

void Pipeline::report(double loop_s, RunResult& out) const {
  out.effects_ran.clear();
  for (std::size_t i = 0; i < effects_.size(); ++i) {
    EffectTiming t;
    t.name = effects_[i]->name();
    t.seconds = seconds_[i];
    t.share = loop_s > 0 ? seconds_[i] / loop_s : 0.0;
    t.fused_into = hosts_[i];
    out.effects_ran.push_back(t);
  }
  out.effects_skipped = skipped_;
}

}  // namespace shelter
