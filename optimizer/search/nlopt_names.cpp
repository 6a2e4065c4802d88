#include "search/nlopt_names.h"

#include <stdexcept>

namespace shelter {

namespace {

struct AlgorithmInfo {
  const char* name;
  nlopt::algorithm algorithm;
  bool native_constraints;  // handles nonlinear inequality constraints itself
};

constexpr AlgorithmInfo kAlgorithms[] = {
    {"GN_ISRES", nlopt::GN_ISRES, true},    {"GN_ORIG_DIRECT_L", nlopt::GN_ORIG_DIRECT_L, true},
    {"LN_BOBYQA", nlopt::LN_BOBYQA, false}, {"LN_COBYLA", nlopt::LN_COBYLA, true},
    {"LN_SBPLX", nlopt::LN_SBPLX, false},
};

const AlgorithmInfo* find_algorithm(const std::string& name) {
  for (const auto& a : kAlgorithms)
    if (name == a.name) return &a;
  return nullptr;
}

}  // namespace

bool nlopt_algorithm_known(const std::string& name) {
  return find_algorithm(name) != nullptr;
}

std::string nlopt_algorithm_names() {
  std::string s;
  for (const auto& a : kAlgorithms) s += (s.empty() ? "" : ", ") + std::string(a.name);
  return s;
}

bool nlopt_native_constraints(const std::string& name) {
  const AlgorithmInfo* a = find_algorithm(name);
  return a && a->native_constraints;
}

nlopt::opt make_nlopt(const std::string& name, unsigned dimension, bool constrained, double xtol) {
  const AlgorithmInfo* it = find_algorithm(name);
  if (!it) throw std::invalid_argument("unknown NLopt algorithm " + name);
  if (!constrained || it->native_constraints) return nlopt::opt(it->algorithm, dimension);
  nlopt::opt outer(nlopt::AUGLAG, dimension);
  nlopt::opt local(it->algorithm, dimension);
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
