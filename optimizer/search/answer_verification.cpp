#include "search/answer_verification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "search/design_score.h"

namespace shelter {

using nlohmann::json;

namespace {

/// The band of `values` at the three finest of `dp` (coarsest first).
GridUncertainty finest_three(const std::vector<double>& dp, const std::vector<double>& values) {
  const std::size_t n = dp.size();
  return grid_uncertainty(dp[n - 3], values[n - 3], dp[n - 2], values[n - 2], dp[n - 1],
                          values[n - 1]);
}

/// The metrics the study scores a design by: its objective's, then its constraints'.
std::vector<std::string> scored_metrics(const OptimizeSpec& spec) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& t : spec.objective)
    if (seen.insert(t.metric).second) out.push_back(t.metric);
  for (const auto& c : spec.constraints)
    if (seen.insert(c.metric).second && !is_design_metric(c.metric)) out.push_back(c.metric);
  return out;
}

DesignVerification verify_design(const OptimizeSpec& spec, const std::vector<Evaluation>& all,
                                 const std::vector<int>& indices) {
  DesignVerification d;
  const std::vector<std::string> names = scored_metrics(spec);
  const int spacings = static_cast<int>(spec.verify.size());
  std::map<std::string, std::vector<double>> series;
  std::map<std::string, double> scatter;
  auto fail = [&d](const std::string& why) {
    if (d.reason.empty()) d.reason = why;
  };
  for (int i : indices) {
    const Evaluation& e = all.at(static_cast<std::size_t>(i));
    d.params = e.params;
    const auto objective = e.status == TrialState::Complete
                               ? objective_value(spec.objective, e.metrics)
                               : std::nullopt;
    const bool scatter_run = e.level >= spacings;
    if (!objective)
      fail(std::string(scatter_run ? "the scatter run, " : "") + "trial " +
           std::to_string(e.trial) + " at dp = " + json(e.fidelity_dp).dump() + " m ended " +
           state_name(e.status) + (e.reason.empty() ? std::string() : ": " + e.reason));
    auto metric = [&e](const std::string& m) {
      const auto it = e.metrics.find(m);
      return it != e.metrics.end() ? it->second : NAN;
    };
    if (scatter_run) {
      d.scatter_trial = e.trial;
      d.scatter_value = objective ? *objective : NAN;
      for (const auto& m : names) scatter[m] = metric(m);
      continue;
    }
    d.trials.push_back(e.trial);
    d.dp.push_back(e.fidelity_dp);
    d.values.push_back(objective ? *objective : NAN);
    for (const auto& m : names) series[m].push_back(metric(m));
  }
  if (static_cast<int>(d.trials.size()) < std::max(3, spacings))
    fail("fewer than " + std::to_string(std::max(3, spacings)) + " spacings ran");
  else if (spec.verify_scatter && d.scatter_trial < 0)
    fail("the scatter run did not run");
  d.ok = d.reason.empty();
  if (!d.ok) return d;
  d.objective = verified_band(finest_three(d.dp, d.values), d.scatter_value);
  for (const auto& m : names) {
    const auto it = scatter.find(m);
    d.metrics[m] =
        verified_band(finest_three(d.dp, series[m]), it != scatter.end() ? it->second : NAN);
  }
  return d;
}

json band_json(const VerifiedBand& b) {
  auto finite = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  const GridUncertainty& u = b.grid;
  return {{"value", finite(b.value)},
          {"uncertainty", finite(b.uncertainty)},
          {"grid_uncertainty", finite(u.uncertainty)},
          {"scatter", finite(b.scatter)},
          {"gci", finite(u.gci)},
          {"observed_order", u.observed},
          {"order", u.order},
          {"extrapolated", finite(u.extrapolated)},
          {"basis", u.basis},
          {"text", value_with_uncertainty(b.value, b.uncertainty)}};
}

/// "12.3 +- 0.4 (grid 0.3, scatter 0.2)": the band and its parts.
std::string band_text(const VerifiedBand& b) {
  std::string out = value_with_uncertainty(b.value, b.uncertainty);
  char buf[96];
  if (std::isfinite(b.scatter))
    std::snprintf(buf, sizeof(buf), " (grid %.2g, scatter %.2g)", b.grid.uncertainty, b.scatter);
  else
    std::snprintf(buf, sizeof(buf), " (grid %.2g, scatter not measured)", b.grid.uncertainty);
  return out + buf;
}

}  // namespace

VerifiedBand verified_band(const GridUncertainty& grid, double scatter_value) {
  VerifiedBand b;
  b.grid = grid;
  b.value = grid.value;
  b.uncertainty = grid.uncertainty;
  if (std::isfinite(scatter_value)) {
    b.scatter = std::sqrt(2.0) * std::fabs(scatter_value - grid.value);
    b.uncertainty = std::hypot(grid.uncertainty, b.scatter);
  }
  return b;
}

std::string value_with_uncertainty(double value, double uncertainty) {
  char buf[96];
  if (!std::isfinite(uncertainty)) {
    std::snprintf(buf, sizeof(buf), "%.4g +- (unknown)", value);
    return buf;
  }
  // Two significant digits in the uncertainty, the value to the same decimal place.
  const double mag = uncertainty > 0 ? std::floor(std::log10(uncertainty)) : -6;
  const int decimals = static_cast<int>(std::clamp(1.0 - mag, 0.0, 8.0));
  std::snprintf(buf, sizeof(buf), "%.*f +- %.*f", decimals, value, decimals, uncertainty);
  return buf;
}

AnswerVerification verify_answer(const OptimizeSpec& spec, const std::vector<Evaluation>& all,
                                 const std::vector<std::vector<int>>& designs) {
  AnswerVerification v;
  for (const auto& indices : designs) v.designs.push_back(verify_design(spec, all, indices));
  if (v.designs.empty()) {
    v.verdict = "not verified";
    v.text = "no design was verified";
    return v;
  }
  const DesignVerification& a = v.designs[0];
  if (!a.ok) {
    v.verdict = "not verified";
    v.text = "the answer was not verified: " + a.reason;
    return v;
  }
  if (v.designs.size() < 2 || !v.designs[1].ok) {
    v.verdict = "no runner-up verified";
    v.text = "the answer is " + band_text(a.objective) +
             (v.designs.size() < 2 ? "; no runner-up to compare with"
                                   : "; the runner-up was not verified: " + v.designs[1].reason);
    return v;
  }
  const DesignVerification& b = v.designs[1];
  v.margin = std::fabs(b.objective.value - a.objective.value);
  v.combined = a.objective.uncertainty + b.objective.uncertainty;
  v.order_kept = a.objective.value <= b.objective.value;
  v.verdict = v.margin > v.combined ? kVerdictDistinguishable : kVerdictWithinGridError;
  char buf[400];
  std::snprintf(buf, sizeof(buf),
                "answer %s, runner-up %s: the margin %.3g %s the uncertainties' sum %.3g%s",
                band_text(a.objective).c_str(), band_text(b.objective).c_str(), v.margin,
                v.margin > v.combined ? "exceeds" : "is within", v.combined,
                v.order_kept ? "" : " (the runner-up is lower at the finest spacing)");
  v.text = buf;
  return v;
}

json verification_json(const AnswerVerification& v, const OptimizeSpec& spec) {
  json spacings = json::array();
  for (const Fidelity& f : spec.verify) spacings.push_back(f.dp ? json(*f.dp) : json(nullptr));
  json designs = json::array();
  for (const auto& d : v.designs) {
    json values = json::array();
    for (double x : d.values) values.push_back(std::isfinite(x) ? json(x) : json(nullptr));
    json out = {
        {"params", d.params}, {"trials", d.trials}, {"dp", d.dp}, {"values", values}, {"ok", d.ok}};
    if (d.scatter_trial >= 0)
      out["scatter_run"] = {
          {"trial", d.scatter_trial},
          {"cfl_factor", kScatterCflFactor},
          {"value", std::isfinite(d.scatter_value) ? json(d.scatter_value) : json(nullptr)}};
    if (!d.ok) out["reason"] = d.reason;
    if (d.ok) {
      out["objective"] = band_json(d.objective);
      out["metrics"] = json::object();
      for (const auto& [name, u] : d.metrics) out["metrics"][name] = band_json(u);
    }
    designs.push_back(std::move(out));
  }
  return {{"spacings", spacings},       {"scatter", spec.verify_scatter},
          {"designs", designs},         {"verdict", v.verdict},
          {"margin", v.margin},         {"combined", v.combined},
          {"order_kept", v.order_kept}, {"text", v.text}};
}

}  // namespace shelter
