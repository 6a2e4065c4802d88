#include "study/grid_axis.h"

#include <cmath>

namespace shelter {

namespace {

using nlohmann::json;

constexpr long kMaxAxisValues = 100000;  // one axis; the whole grid has its own cap

bool read_number(const json& o, const char* key, const std::string& path,
                 std::vector<InputProblem>& problems, double& out) {
  if (!o.contains(key)) {
    problems.push_back({path + "/" + key, "required"});
    return false;
  }
  if (!o[key].is_number() || !std::isfinite(o[key].get<double>())) {
    problems.push_back({path + "/" + key, "must be a finite number"});
    return false;
  }
  out = o[key].get<double>();
  return true;
}

json value_of(double v, bool integral) {
  if (integral && std::abs(v - std::round(v)) < 1e-9) return json(std::llround(v));
  return json(v);
}

std::vector<json> range_values(const json& spec, const std::string& path,
                               std::vector<InputProblem>& problems) {
  const std::size_t before = problems.size();
  for (const auto& [k, v] : spec.items())
    if (k != "from" && k != "to" && k != "steps" && k != "step" && k != "scale")
      problems.push_back({path + "/" + k, "unknown key (allowed: from, to, steps, step, scale)"});
  double from = 0, to = 0;
  const bool ok =
      read_number(spec, "from", path, problems, from) & read_number(spec, "to", path, problems, to);
  if (ok && !(to > from))
    problems.push_back({path + "/to", "must be greater than from (inverted or empty range)"});
  const bool has_steps = spec.contains("steps"), has_step = spec.contains("step");
  if (has_steps == has_step) {
    problems.push_back({path, "needs exactly one of steps (a count) or step (an increment)"});
    return {};
  }
  std::string scale = "linear";
  if (spec.contains("scale")) {
    if (!spec["scale"].is_string() || (spec["scale"] != "linear" && spec["scale"] != "log"))
      problems.push_back({path + "/scale", "must be \"linear\" or \"log\""});
    else
      scale = spec["scale"].get<std::string>();
    if (has_step) problems.push_back({path + "/scale", "applies only with steps"});
  }
  if (scale == "log" && ok && from <= 0)
    problems.push_back({path + "/from", "must be > 0 on a log scale"});
  const bool integral = spec.contains("from") && spec["from"].is_number_integer() &&
                        spec.contains("to") && spec["to"].is_number_integer();
  std::vector<json> values;
  if (has_steps) {
    const json& s = spec["steps"];
    if (!s.is_number_integer() || s.get<long>() < 2 || s.get<long>() > kMaxAxisValues) {
      problems.push_back({path + "/steps", "must be an integer from 2 to 100000"});
      return {};
    }
    if (problems.size() != before) return {};
    const long n = s.get<long>();
    for (long i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / static_cast<double>(n - 1);
      const double v = i == n - 1       ? to
                       : scale == "log" ? from * std::pow(to / from, f)
                                        : from + static_cast<double>(i) * (to - from) /
                                                     static_cast<double>(n - 1);
      values.push_back(value_of(v, integral && scale == "linear"));
    }
    return values;
  }
  double step = 0;
  if (!read_number(spec, "step", path, problems, step)) return {};
  if (!(step > 0)) problems.push_back({path + "/step", "must be > 0"});
  if (problems.size() != before) return {};
  const double count = std::floor((to - from) / step * (1 + 1e-12)) + 1;
  if (count > kMaxAxisValues) {
    problems.push_back({path + "/step", "gives more than 100000 values"});
    return {};
  }
  const bool integral_step = integral && spec["step"].is_number_integer();
  for (long i = 0; i < static_cast<long>(count); ++i)
    values.push_back(value_of(from + static_cast<double>(i) * step, integral_step));
  return values;
}

}  // namespace

GridAxis parse_grid_axis(const std::string& pointer, const json& spec, const std::string& path,
                         std::vector<InputProblem>& problems) {
  GridAxis axis{pointer, {}};
  if (pointer.empty() || pointer[0] != '/') {
    problems.push_back({path, "must be a JSON pointer starting with '/'"});
    return axis;
  }
  if (spec.is_array()) {
    if (spec.empty()) problems.push_back({path, "must list at least one value"});
    for (std::size_t i = 0; i < spec.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j)
        if (spec[j] == spec[i]) {
          problems.push_back({path + "/" + std::to_string(i), "duplicate value " + spec[i].dump()});
          break;
        }
    }
    axis.values.assign(spec.begin(), spec.end());
    return axis;
  }
  if (spec.is_object()) {
    axis.values = range_values(spec, path, problems);
    return axis;
  }
  problems.push_back({path, "must be a list of values or {from, to, steps} or {from, to, step}"});
  return axis;
}

}  // namespace shelter
