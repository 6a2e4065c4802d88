#include "reports/paper_checks.h"

#include <cmath>
#include <cstdio>

namespace shelter {

namespace {

std::string unit_of(const std::string& metric) {
  auto ends = [&](const char* s) {
    const std::string e(s);
    return metric.size() >= e.size() && metric.compare(metric.size() - e.size(), e.size(), e) == 0;
  };
  if (ends("_star")) return "";
  if (ends("_g")) return " g";
  if (ends("_deg")) return " deg";
  if (metric == "h2" || metric == "h2_local") return " m";
  if (metric == "u2" || metric == "u2_local") return " m/s";
  return " N";
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3g", v);
  return b;
}

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.0f%%", v);
  return b;
}

std::string show(const Term& t) {
  return t.label + " " + num(*t.value.value) + unit_of(t.metric);
}

/// Starts a check: records each term; inconclusive (with the reasons) unless all are there.
bool gather(Check& c, const std::vector<const Term*>& terms) {
  std::string missing;
  for (const Term* t : terms) {
    if (t->value.trial) c.trials.push_back(t->value.trial->id);
    if (t->value.value)
      c.numbers[t->label + " " + t->metric] = *t->value.value;
    else
      missing += (missing.empty() ? "" : "; ") + t->value.missing;
  }
  if (missing.empty()) return true;
  c.verdict = Verdict::Inconclusive;
  c.result = "not available: " + missing;
  return false;
}

Check start(const std::string& what, const std::string& rule) {
  Check c;
  c.what = what;
  c.rule = rule;
  return c;
}

const char* const kDirection = "direction: agrees when the sign matches";

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Agrees:
      return "agrees";
    case Verdict::Disagrees:
      return "disagrees";
    default:
      return "inconclusive";
  }
}

Check check_less(const std::string& what, const Term& low, const Term& high) {
  Check c = start(what, kDirection);
  if (!gather(c, {&low, &high})) return c;
  const double a = *low.value.value, b = *high.value.value;
  const bool ok = a < b;
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  c.result = show(low) + (ok ? " < " : " >= ") + show(high);
  if (b != 0) {
    const double d = 100.0 * (a / b - 1.0);
    c.result += " (" + pct(std::abs(d)) + (d < 0 ? " lower" : " higher") + ")";
  }
  return c;
}

Check check_ordered(const std::string& what, const std::vector<Term>& ascending) {
  Check c = start(what, kDirection);
  std::vector<const Term*> terms;
  for (const auto& t : ascending) terms.push_back(&t);
  if (!gather(c, terms)) return c;
  bool ok = true;
  for (std::size_t i = 0; i < ascending.size(); ++i) {
    if (i > 0) {
      const bool step = *ascending[i - 1].value.value < *ascending[i].value.value;
      ok = ok && step;
      c.result += step ? " < " : " >= ";
    }
    c.result += show(ascending[i]);
  }
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  return c;
}

Check check_reduction(const std::string& what, const Term& reduced, const Term& base,
                      double seed_pct, Claim claim) {
  const std::string seed =
      claim == Claim::About ? "about " + pct(seed_pct) : "over " + pct(seed_pct);
  Check c = start(what, claim == Claim::About
                            ? "about " + pct(seed_pct) + ": agrees within ±15 percentage points (" +
                                  pct(seed_pct - kPercentTolerance) + " to " +
                                  pct(seed_pct + kPercentTolerance) + ")"
                            : "over " + pct(seed_pct) + ": agrees at " +
                                  pct(seed_pct - kPercentTolerance) +
                                  " or more (the same 15-point tolerance)");
  if (!gather(c, {&reduced, &base})) return c;
  const double a = *reduced.value.value, b = *base.value.value;
  if (!(b > 0)) {
    c.verdict = Verdict::Inconclusive;
    c.result = "no reduction to take: " + show(base) + " is not positive";
    return c;
  }
  const double r = 100.0 * (1.0 - a / b);
  c.numbers["reduction_pct"] = r;
  const bool ok = claim == Claim::About ? std::abs(r - seed_pct) <= kPercentTolerance
                                        : r >= seed_pct - kPercentTolerance;
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  c.result = "reduction " + pct(r) + " (" + show(reduced) + " against " + show(base) +
             ") vs the seed's " + seed;
  return c;
}

Check check_below(const std::string& what, const Term& v, double limit) {
  Check c = start(what, "limit: agrees when strictly below " + num(limit) + unit_of(v.metric));
  if (!gather(c, {&v})) return c;
  const bool ok = *v.value.value < limit;
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  c.result = show(v) + (ok ? " < " : " >= ") + num(limit) + unit_of(v.metric);
  return c;
}

Check check_about_range(const std::string& what, const Term& v, double lo, double hi) {
  const std::string u = unit_of(v.metric);
  Check c =
      start(what, "about " + num(lo) + "-" + num(hi) + u + ": agrees within " +
                      num(kAngleTolerance) + u + " of the range (" + num(lo - kAngleTolerance) +
                      " to " + num(hi + kAngleTolerance) + u + ")");
  if (!gather(c, {&v})) return c;
  const double x = *v.value.value;
  const bool ok = x >= lo - kAngleTolerance && x <= hi + kAngleTolerance;
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  c.result = show(v) + (ok ? " within " : " outside ") + num(lo - kAngleTolerance) + "-" +
             num(hi + kAngleTolerance) + u;
  return c;
}

Check check_dominant(const std::string& what, const Term& main, const std::vector<Term>& others) {
  Check c = start(what, kDirection);
  std::vector<const Term*> terms = {&main};
  for (const auto& t : others) terms.push_back(&t);
  if (!gather(c, terms)) return c;
  bool ok = true;
  c.result = show(main);
  for (const auto& t : others) {
    const bool above = *main.value.value > *t.value.value;
    ok = ok && above;
    c.result += (above ? " > " : " <= ") + show(t);
    c.result += &t == &others.back() ? "" : ",";
  }
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  return c;
}

Check check_all_less(const std::string& what, const std::vector<std::pair<Term, Term>>& pairs) {
  Check c = start(what, "direction: agrees when every one is lower");
  std::vector<const Term*> terms;
  for (const auto& [a, b] : pairs) {
    terms.push_back(&a);
    terms.push_back(&b);
  }
  if (!gather(c, terms)) return c;
  bool ok = true;
  for (const auto& [a, b] : pairs) {
    const bool lower = *a.value.value < *b.value.value;
    ok = ok && lower;
    c.result += (c.result.empty() ? "" : "; ") + show(a) + (lower ? " < " : " >= ") + show(b);
  }
  c.verdict = ok ? Verdict::Agrees : Verdict::Disagrees;
  return c;
}

Verdict combine(const std::vector<const Check*>& checks) {
  if (checks.empty()) return Verdict::Inconclusive;
  bool inconclusive = false;
  for (const Check* c : checks) {
    if (c->verdict == Verdict::Disagrees) return Verdict::Disagrees;
    inconclusive = inconclusive || c->verdict == Verdict::Inconclusive;
  }
  return inconclusive ? Verdict::Inconclusive : Verdict::Agrees;
}

}  // namespace shelter
