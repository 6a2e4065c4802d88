#pragma once
/// The comparison rules of the paper report: each check compares stored numbers with
/// one claim of the seed and gives agrees / disagrees / inconclusive with the rule in words.
/// Rules: a direction claim (a < b, an order) agrees when the sign matches; "about X%" agrees
/// within ±15 percentage points; "over X%" / "X% or more" agrees at X - 15 points or more (the
/// same tolerance, the seed's percentages being read off figures of wave-averaged data); a limit
/// (< 1.5, < 0.2 g, < 3 deg) is strict; "about a-b deg" agrees within 1 deg of the range. A check
/// is inconclusive when a number it needs is missing (no trial, not complete, no such metric).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/paper_trials.h"

namespace shelter {

/// Tolerance of a percentage claim, in percentage points.
constexpr double kPercentTolerance = 15.0;
/// Tolerance of an angle range claim, degrees.
constexpr double kAngleTolerance = 1.0;

/// The outcome of a check or a statement.
enum class Verdict { Agrees, Disagrees, Inconclusive };

/// "agrees", "disagrees" or "inconclusive".
const char* verdict_name(Verdict v);

/// One named number of a check: a metric of a case, with the label it is printed under.
struct Term {
  std::string label;   ///< e.g. "elastic", "streamline"
  std::string metric;  ///< metric name (sets the unit)
  PaperValue value;    ///< the number, or why there is none
};

/// One comparison of stored numbers with a claim.
struct Check {
  std::string where;                        ///< which bore and resolution, set by the statement
  std::string what;                         ///< the claim checked
  std::string result;                       ///< our numbers and how the rule reads them
  std::string rule;                         ///< the rule, in words
  Verdict verdict = Verdict::Inconclusive;  ///< the outcome
  double dp = 0;                            ///< resolution of the trials (m)
  double column = 0;                        ///< water column height of the trials (m)
  std::vector<std::int64_t> trials;         ///< trial row ids used
  nlohmann::json numbers = nlohmann::json::object();  ///< each term and derived number
};

/// Claim: `low` < `high` (direction).
Check check_less(const std::string& what, const Term& low, const Term& high);
/// Claim: the terms are in strictly increasing order (direction).
Check check_ordered(const std::string& what, const std::vector<Term>& ascending);
/// How a percentage is claimed.
enum class Claim { About, AtLeast };
/// Claim: `reduced` is `seed_pct`% (About) or at least that (AtLeast) below `base`.
Check check_reduction(const std::string& what, const Term& reduced, const Term& base,
                      double seed_pct, Claim claim);
/// Claim: the value is below `limit` (strict).
Check check_below(const std::string& what, const Term& v, double limit);
/// Claim: the value is about `lo`-`hi` (within kAngleTolerance of the range).
Check check_about_range(const std::string& what, const Term& v, double lo, double hi);
/// Claim: `main` is larger than each of `others` (direction).
Check check_dominant(const std::string& what, const Term& main, const std::vector<Term>& others);
/// Claim: the first of each pair is below the second (direction, every pair).
Check check_all_less(const std::string& what, const std::vector<std::pair<Term, Term>>& pairs);

/// The statement's outcome from its checks: disagrees when any check disagrees, else
/// inconclusive when any is inconclusive (or there are none), else agrees.
Verdict combine(const std::vector<const Check*>& checks);

}  // namespace shelter
