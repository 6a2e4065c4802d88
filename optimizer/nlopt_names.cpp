#include "nlopt_names.h"

#include <map>
#include <stdexcept>

namespace shelter {

namespace {

struct AlgorithmInfo {
  nlopt::algorithm algorithm;
  bool native_constraints;  // handles nonlinear inequality constraints itself
};

const std::map<std::string, AlgorithmInfo>& algorithms() {
  static const std::map<std::string, AlgorithmInfo> table = {
      {"LN_COBYLA", {nlopt::LN_COBYLA, true}},
      {"GN_ORIG_DIRECT_L", {nlopt::GN_ORIG_DIRECT_L, true}},
      {"GN_ISRES", {nlopt::GN_ISRES, true}},
      {"LN_BOBYQA", {nlopt::LN_BOBYQA, false}},
      {"LN_SBPLX", {nlopt::LN_SBPLX, false}},
  };
  return table;
}

}  // namespace

bool nlopt_algorithm_known(const std::string& name) {
  return algorithms().count(name) > 0;
}

std::string nlopt_algorithm_names() {
  std::string s;
  for (const auto& [name, info] : algorithms()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

bool nlopt_native_constraints(const std::string& name) {
  return algorithms().at(name).native_constraints;
}

nlopt::opt make_nlopt(const std::string& name, unsigned dimension, bool constrained, double xtol) {
  const auto it = algorithms().find(name);
  if (it == algorithms().end()) throw std::invalid_argument("unknown NLopt algorithm " + name);
  if (!constrained || it->second.native_constraints)
    return nlopt::opt(it->second.algorithm, dimension);
  nlopt::opt outer(nlopt::AUGLAG, dimension);
  nlopt::opt local(it->second.algorithm, dimension);
  local.set_xtol_rel(xtol);
  local.set_xtol_abs(std::vector<double>(dimension, xtol));
  outer.set_local_optimizer(local);
  return outer;
}

std::string nlopt_result_words(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopped: objective reached stopval";
    case nlopt::FTOL_REACHED:
      return "converged: ftol reached";
    case nlopt::XTOL_REACHED:
      return "converged: xtol_rel reached";
    case nlopt::MAXEVAL_REACHED:
      return "stopped: max_evals reached";
    case nlopt::MAXTIME_REACHED:
      return "stopped: max_wall_s reached";
    case nlopt::FAILURE:
      return "failed: NLopt reported a generic failure";
    case nlopt::INVALID_ARGS:
      return "failed: invalid arguments (bounds, tolerances or algorithm)";
    case nlopt::OUT_OF_MEMORY:
      return "failed: out of memory";
    case nlopt::ROUNDOFF_LIMITED:
      return "stopped: roundoff errors limited progress";
    case nlopt::FORCED_STOP:
      return "stopped: forced stop (cancelled or max_wall_s reached)";
    default:
      return "NLopt result " + std::to_string(static_cast<int>(r));
  }
}

}  // namespace shelter
