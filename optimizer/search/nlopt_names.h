#pragma once
/// NLopt by name and in words: the algorithms a study may ask for, how each is set up (AUGLAG
/// around the local methods without constraint support), and result codes as text.
#include <nlopt.hpp>
#include <string>

namespace shelter {

/// True for an algorithm a study may name.
bool nlopt_algorithm_known(const std::string& name);

/// The names a study may use, for messages.
std::string nlopt_algorithm_names();

/// An optimiser for `name` over `dimension` variables; with constraints, a method without
/// native support (LN_BOBYQA, LN_SBPLX) runs inside AUGLAG, its local search stopping at
/// `xtol` (relative and absolute, on variables scaled to [0, 1]). Throws
/// std::invalid_argument when the name is unknown.
nlopt::opt make_nlopt(const std::string& name, unsigned dimension, bool constrained, double xtol);

/// True when `name` handles nonlinear inequality constraints itself.
bool nlopt_native_constraints(const std::string& name);

/// NLopt's result code in words, e.g. "stopped: max_evals reached".
std::string nlopt_result_words(nlopt::result r);

}  // namespace shelter
