#include "study/optimize_spec.h"

#include <cmath>
#include <regex>
#include <set>
#include <stdexcept>

#include "execution/running_max.h"
#include "scene/json_reader.h"
#include "search/nlopt_names.h"
#include "study/study_spec.h"

namespace shelter {

using nlohmann::json;

namespace {

bool finite_number(const json& j) {
  return j.is_number() && std::isfinite(j.get<double>());
}

void read_continuous(const std::string& ptr, const json& v, const std::string& path,
                     std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  JsonReader reader(problems);
  if (!reader.object(v, path, {"min", "max", "initial", "scale"})) return;
  ContinuousVariable var;
  var.pointer = ptr;
  bool ok = true;
  for (const char* key : {"min", "max"})
    if (!v.contains(key) || !finite_number(v[key])) {
      problems.push_back({path + "/" + key, "required: a finite number"});
      ok = false;
    }
  if (!ok) return;
  var.min = v["min"].get<double>();
  var.max = v["max"].get<double>();
  if (!(var.min < var.max)) {
    problems.push_back({path + "/max", "must be greater than min"});
    return;
  }
  if (v.contains("initial")) {
    if (!finite_number(v["initial"]))
      problems.push_back({path + "/initial", "must be a finite number"});
    else if (v["initial"].get<double>() < var.min || v["initial"].get<double>() > var.max)
      problems.push_back({path + "/initial", "must lie within [min, max]"});
    else
      var.initial = v["initial"].get<double>();
  }
  std::string scale = "linear";
  reader.string(v, "scale", path, scale);
  if (scale != "linear" && scale != "log")
    problems.push_back({path + "/scale", "must be \"linear\" or \"log\""});
  var.log = scale == "log";
  if (var.log && !(var.min > 0)) problems.push_back({path + "/min", "must be > 0 on a log scale"});
  spec.variables.push_back(var);
}

void read_variables(const json& doc, std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  if (!doc.contains("variables")) {
    problems.push_back({"/variables", "required"});
    return;
  }
  const json& vars = doc["variables"];
  if (!vars.is_object() || vars.empty()) {
    problems.push_back({"/variables",
                        "must be a non-empty object of {\"/json/pointer\": "
                        "{min, max[, initial, scale]} or {choices}}"});
    return;
  }
  for (const auto& [ptr, v] : vars.items()) {
    const std::string path = "/variables/" + pointer_escape(ptr);
    if (ptr.empty() || ptr[0] != '/') {
      problems.push_back({path, "must be a JSON pointer starting with '/'"});
      continue;
    }
    if (v.is_object() && v.contains("choices")) {
      JsonReader(problems).object(v, path, {"choices"});
      const json& c = v["choices"];
      if (!c.is_array() || c.empty()) {
        problems.push_back({path + "/choices", "must be a non-empty list of values"});
        continue;
      }
      spec.choices.push_back({ptr, std::vector<json>(c.begin(), c.end())});
    } else if (v.is_object()) {
      read_continuous(ptr, v, path, problems, spec);
    } else {
      problems.push_back({path, "must be {min, max[, initial, scale]} or {choices: [...]}"});
    }
  }
  if (spec.combinations() > kMaxCombinations)
    problems.push_back({"/variables", "has " + std::to_string(spec.combinations()) +
                                          " combinations of choices, more than the limit of " +
                                          std::to_string(kMaxCombinations)});
}

void read_objective(const json& doc, std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  if (!doc.contains("objective")) {
    problems.push_back({"/objective",
                        "required: a metric name or a list of {metric, weight, "
                        "scale}"});
    return;
  }
  const json& o = doc["objective"];
  if (o.is_string() && !o.get<std::string>().empty()) {
    spec.objective.push_back({o.get<std::string>(), 1.0, 1.0});
    return;
  }
  if (!o.is_array() || o.empty()) {
    problems.push_back({"/objective",
                        "must be a metric name or a non-empty list of {metric, "
                        "weight, scale}"});
    return;
  }
  for (std::size_t i = 0; i < o.size(); ++i) {
    const std::string path = "/objective/" + std::to_string(i);
    JsonReader reader(problems);
    if (!reader.object(o[i], path, {"metric", "weight", "scale"})) continue;
    ObjectiveTerm term;
    if (!o[i].contains("metric") || !o[i]["metric"].is_string() ||
        o[i]["metric"].get<std::string>().empty())
      problems.push_back({path + "/metric", "required: a metric name"});
    else
      term.metric = o[i]["metric"].get<std::string>();
    reader.number(o[i], "weight", path, term.weight);
    if (!o[i].contains("scale"))
      problems.push_back({path + "/scale", "required: the metric's normalising value (> 0)"});
    else if (reader.number(o[i], "scale", path, term.scale))
      reader.positive(term.scale, path + "/scale");
    spec.objective.push_back(term);
  }
}

void read_constraints(const json& doc, std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  if (!doc.contains("constraints")) return;
  const json& c = doc["constraints"];
  if (!c.is_array()) {
    problems.push_back({"/constraints",
                        "must be a list of \"metric <= value\" or "
                        "\"metric >= value\""});
    return;
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    MetricConstraint mc;
    if (!c[i].is_string() || !parse_metric_constraint(c[i].get<std::string>(), mc))
      problems.push_back({"/constraints/" + std::to_string(i),
                          "must read \"metric <= value\" or \"metric >= value\""});
    else
      spec.constraints.push_back(mc);
  }
}

void read_fidelity(const json& doc, const std::string& key, std::vector<InputProblem>& problems,
                   Fidelity& out, int* best) {
  if (!doc.contains(key)) return;
  const std::string path = "/" + key;
  JsonReader reader(problems);
  std::set<std::string> allowed = {"dp", "dp_body"};
  if (best) allowed.insert("best");
  if (!reader.object(doc[key], path, allowed)) return;
  for (const char* f : {"dp", "dp_body"}) {
    std::optional<double> v;
    if (reader.nullable_number(doc[key], f, path, v) && v) reader.positive(*v, path + "/" + f);
    (std::string(f) == "dp" ? out.dp : out.dp_body) = v;
  }
  if (best) {
    double b = 0;
    if (doc[key].contains("best") && reader.number(doc[key], "best", path, b) &&
        (b < 1 || b > 100 || b != std::floor(b)))
      problems.push_back({path + "/best", "must be an integer in 1..100"});
    *best = static_cast<int>(b);
  }
}

/// `verify`: {"designs": n (default 2), "dp": [coarse ... fine], "dp_body": [...] (optional,
/// as many), "scatter": true (default) | false}. Three to six spacings, strictly decreasing:
/// the grid convergence index needs three, and a refinement ratio near 1 makes it meaningless.
/// `scatter` adds a run per design at the finest spacing with a perturbed time step.
void read_verify(const json& doc, std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  if (!doc.contains("verify")) return;
  const std::string path = "/verify";
  JsonReader reader(problems);
  if (!reader.object(doc["verify"], path, {"designs", "dp", "dp_body", "scatter"})) return;
  const json& v = doc["verify"];
  double designs = 2;
  if (reader.number(v, "designs", path, designs) &&
      (designs < 1 || designs > 10 || designs != std::floor(designs)))
    problems.push_back({path + "/designs", "must be an integer in 1..10"});
  auto spacings = [&](const char* key, bool required) {
    std::vector<double> out;
    const std::string at = path + "/" + key;
    if (!v.contains(key)) {
      if (required) problems.push_back({at, "required: three or more spacings, coarsest first"});
      return out;
    }
    if (!v[key].is_array() || v[key].size() < 3 || v[key].size() > 6) {
      problems.push_back({at, "must be an array of 3 to 6 spacings (m), coarsest first"});
      return out;
    }
    for (std::size_t i = 0; i < v[key].size(); ++i) {
      const std::string item = at + "/" + std::to_string(i);
      if (!v[key][i].is_number()) {
        problems.push_back({item, "must be a number"});
        continue;
      }
      const double h = v[key][i].get<double>();
      if (!(h > 0))
        problems.push_back({item, "must be > 0"});
      else if (!out.empty() && !(h < out.back() / 1.05))
        problems.push_back({item,
                            "must be at least 5% below the spacing before it (coarsest "
                            "first, a refinement ratio above 1.05)"});
      out.push_back(h);
    }
    return out;
  };
  const std::vector<double> dp = spacings("dp", true), dp_body = spacings("dp_body", false);
  if (!dp_body.empty() && dp_body.size() != dp.size())
    problems.push_back({path + "/dp_body", "must have as many spacings as /verify/dp"});
  if (v.contains("scatter")) {
    if (v["scatter"].is_boolean())
      spec.verify_scatter = v["scatter"].get<bool>();
    else
      problems.push_back({path + "/scatter", "must be true or false"});
  }
  spec.verify_designs = static_cast<int>(designs);
  spec.verify.clear();
  for (std::size_t i = 0; i < dp.size(); ++i) {
    Fidelity f;
    f.dp = dp[i];
    if (dp_body.size() == dp.size()) f.dp_body = dp_body[i];
    spec.verify.push_back(f);
  }
}

void read_run_controls(const json& doc, std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  JsonReader reader(problems);
  reader.string(doc, "algorithm", "", spec.algorithm);
  if (!nlopt_algorithm_known(spec.algorithm))
    problems.push_back({"/algorithm", "must be one of " + nlopt_algorithm_names()});
  double evals = spec.max_evals;
  if (reader.number(doc, "max_evals", "", evals) &&
      (evals < 1 || evals > kMaxEvalsLimit || evals != std::floor(evals)))
    problems.push_back(
        {"/max_evals", "must be an integer in 1.." + std::to_string(kMaxEvalsLimit)});
  spec.max_evals = static_cast<int>(evals);
  std::optional<double> wall;
  if (reader.nullable_number(doc, "max_wall_s", "", wall) && wall)
    reader.positive(*wall, "/max_wall_s");
  spec.max_wall_s = wall;
  if (reader.number(doc, "xtol_rel", "", spec.xtol_rel))
    reader.positive(spec.xtol_rel, "/xtol_rel");
  double seed = 0;
  if (reader.number(doc, "seed", "", seed) &&
      (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed)))
    problems.push_back({"/seed", "must be an integer in 0..4294967295"});
  spec.seed = static_cast<unsigned>(seed);
  if (reader.string(doc, "initial", "", spec.initial) && spec.initial.empty())
    problems.push_back({"/initial", "must be \"center\" or a preset or scene file"});
  std::optional<double> penalty;
  if (reader.nullable_number(doc, "penalty", "", penalty) && penalty && !std::isfinite(*penalty))
    problems.push_back({"/penalty", "must be a finite number"});
  spec.penalty = penalty;
  double starts = 1;
  if (reader.number(doc, "starts", "", starts)) {
    if (starts < 1 || starts != std::floor(starts) ||
        starts * static_cast<double>(spec.combinations()) > kMaxCombinations)
      problems.push_back({"/starts", "must be an integer >= 1 with starts x combinations (" +
                                         std::to_string(spec.combinations()) + ") at most " +
                                         std::to_string(kMaxCombinations)});
    else if (starts > 1 && spec.variables.empty())
      problems.push_back({"/starts", "needs a continuous variable to start from elsewhere"});
    else
      spec.starts = static_cast<int>(starts);
  }
  if (doc.contains("pruning")) {
    double factor = 1;
    if (reader.object(doc["pruning"], "/pruning", {"factor"}) &&
        reader.number(doc["pruning"], "factor", "/pruning", factor)) {
      if (!(factor >= 1)) problems.push_back({"/pruning/factor", "must be >= 1"});
      spec.prune_factor = factor;
    }
    if (!is_prunable_metric(spec.single_metric()))
      problems.push_back({"/pruning", "needs an objective of one max-type metric (" +
                                          prunable_metric_names() +
                                          "), where stopping early is exact"});
  }
}

void read_record(const json& doc, std::vector<InputProblem>& problems, OptimizeSpec& spec) {
  if (!doc.contains("record")) return;
  const json& r = doc["record"];
  if (!r.is_array()) {
    problems.push_back({"/record", "must be a list of metric names"});
    return;
  }
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!r[i].is_string() || r[i].get<std::string>().empty())
      problems.push_back({"/record/" + std::to_string(i), "must be a metric name"});
    else
      spec.record.push_back(r[i].get<std::string>());
}

}  // namespace

std::string OptimizeSpec::single_metric() const {
  return objective.size() == 1 && objective[0].weight == 1 && objective[0].scale == 1
             ? objective[0].metric
             : "";
}

std::size_t OptimizeSpec::runs() const {
  return combinations() * static_cast<std::size_t>(starts);
}

int OptimizeSpec::verify_levels() const {
  if (verify.empty()) return 0;
  return static_cast<int>(verify.size()) + (verify_scatter ? 1 : 0);
}

Fidelity OptimizeSpec::verify_fidelity(int level) const {
  const auto spacings = static_cast<int>(verify.size());
  if (level < 0 || level >= verify_levels())
    throw std::out_of_range("verify run " + std::to_string(level) + " of " +
                            std::to_string(verify_levels()));
  if (level < spacings) return verify[static_cast<std::size_t>(level)];
  Fidelity f = verify.back();
  f.cfl_factor = kScatterCflFactor;
  return f;
}

std::size_t OptimizeSpec::combinations() const {
  std::size_t n = 1;
  for (const auto& c : choices) n *= std::max<std::size_t>(c.choices.size(), 1);
  return n;
}

bool parse_metric_constraint(const std::string& text, MetricConstraint& out) {
  const std::regex re(R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=)\s*(\S+)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) return false;
  try {
    std::size_t used = 0;
    const std::string number = m[3].str();
    out.limit = std::stod(number, &used);
    if (used != number.size() || !std::isfinite(out.limit)) return false;
  } catch (const std::exception&) {
    return false;
  }
  out.metric = m[1].str();
  out.upper = m[2].str() == "<=";
  out.text = text;
  return true;
}

OptimizeSpec parse_optimize_spec(const json& doc) {
  std::vector<InputProblem> problems;
  require_study_object(
      doc, problems,
      {"kind",      "name",        "description", "base_scene", "overrides",  "variables",
       "objective", "constraints", "algorithm",   "max_evals",  "max_wall_s", "xtol_rel",
       "seed",      "initial",     "starts",      "penalty",    "fidelity",   "refine",
       "verify",    "pruning",     "record",      "scenarios",  "aggregate"});
  OptimizeSpec spec;
  spec.source = doc;
  JsonReader reader(problems);
  std::string kind;
  if (!doc.contains("kind") || !reader.string(doc, "kind", "", kind) || kind != "optimize")
    problems.push_back({"/kind", "must be \"optimize\""});
  read_study_name(doc, problems, spec.name, spec.description);
  read_base_scene(doc, problems, spec.base_scene, "required");
  read_study_overrides(doc, problems, spec.overrides);
  read_variables(doc, problems, spec);
  read_objective(doc, problems, spec);
  read_constraints(doc, problems, spec);
  read_run_controls(doc, problems, spec);
  read_fidelity(doc, "fidelity", problems, spec.fidelity, nullptr);
  read_fidelity(doc, "refine", problems, spec.refine, &spec.refine_best);
  if (doc.contains("refine") && doc["refine"].is_object() && !doc["refine"].contains("best"))
    problems.push_back({"/refine/best", "required: how many of the best designs to re-run"});
  read_verify(doc, problems, spec);
  read_record(doc, problems, spec);
  read_scenarios(doc, problems, spec.scenarios, spec.aggregate);
  if (!problems.empty()) throw InputError(problems);
  return spec;
}

}  // namespace shelter
