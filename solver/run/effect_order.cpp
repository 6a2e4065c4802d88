#include "run/effect_order.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "effects/state_fields.h"

namespace shelter {

namespace {

/// `from` must run before `to` because of `field` (from_role: "writes" or "adds to",
/// to_role: "adds to" or "reads").
struct Edge {
  std::size_t from, to;
  std::string field;
  const char* from_role;
  const char* to_role;
};

/// Who writes, adds to and reads one field in one phase.
struct FieldUse {
  std::vector<std::size_t> writers, adders, readers;
};

using Accesses = std::vector<std::vector<StageAccess>>;

void check_closed(const std::vector<const Effect*>& effects, const Accesses& access) {
  std::set<std::string> available(field::kInitial.begin(), field::kInitial.end());
  for (const auto& list : access)
    for (const StageAccess& a : list) available.insert(a.writes.begin(), a.writes.end());
  for (std::size_t i = 0; i < effects.size(); ++i)
    for (const StageAccess& a : access[i])
      for (const auto* names : {&a.reads, &a.adds})
        for (const std::string& name : *names)
          if (!available.count(name))
            throw std::logic_error(effects[i]->name() +
                                   (names == &a.reads ? " reads " : " adds to ") + name + " in " +
                                   stage_name(a.stage) +
                                   ", which no effect of this pipeline writes and the initial "
                                   "state does not hold");
}

std::string describe(const std::vector<const Effect*>& effects, const Edge& e) {
  return effects[e.from]->name() + " before " + effects[e.to]->name() + " (" +
         effects[e.from]->name() + " " + e.from_role + " " + e.field + ", which " +
         effects[e.to]->name() + " " + e.to_role + ")";
}

/// Names one cycle among the effects not yet placed (each has a predecessor among them).
[[noreturn]] void throw_cycle(const std::vector<const Effect*>& effects,
                              const std::vector<Edge>& edges, const std::vector<bool>& placed,
                              std::size_t start, Stage stage) {
  std::vector<const Edge*> path;
  std::map<std::size_t, std::size_t> seen;  // effect -> position in path
  std::size_t at = start;
  while (!seen.count(at)) {
    seen[at] = path.size();
    const Edge* in = nullptr;
    for (const Edge& e : edges)
      if (e.to == at && !placed[e.from]) in = &e;
    path.push_back(in);
    at = in->from;
  }
  std::string what;
  for (std::size_t k = path.size(); k-- > seen[at];)
    what += (what.empty() ? "" : ", ") + describe(effects, *path[k]);
  throw std::logic_error(std::string("the declarations of stage ") + stage_name(stage) +
                         " form a cycle: " + what);
}

std::vector<std::size_t> order_phase(const std::vector<const Effect*>& effects,
                                     const Accesses& access, Stage stage) {
  std::vector<bool> member(effects.size(), stage == kStageInit);  // init calls every effect
  std::map<std::string, FieldUse> uses;
  for (std::size_t i = 0; i < effects.size(); ++i)
    for (const StageAccess& a : access[i]) {
      if (a.stage != stage) continue;
      member[i] = true;
      for (const auto& f : a.writes) uses[f].writers.push_back(i);
      for (const auto& f : a.adds) uses[f].adders.push_back(i);
      for (const auto& f : a.reads) uses[f].readers.push_back(i);
    }
  std::vector<Edge> edges;
  for (const auto& [name, use] : uses) {
    if (use.writers.size() > 1)
      throw std::logic_error(effects[use.writers[1]]->name() + " writes " + name + " in " +
                             stage_name(stage) + ", which " + effects[use.writers[0]]->name() +
                             " writes too");
    for (std::size_t w : use.writers)
      for (std::size_t a : use.adders)
        if (w != a) edges.push_back({w, a, name, "writes", "adds to"});
    for (const auto* before : {&use.writers, &use.adders})
      for (std::size_t b : *before)
        for (std::size_t r : use.readers)
          if (b != r)
            edges.push_back({b, r, name, before == &use.writers ? "writes" : "adds to", "reads"});
  }
  std::vector<std::size_t> waiting(effects.size(), 0), order;
  for (const Edge& e : edges) ++waiting[e.to];
  std::vector<bool> placed(effects.size(), false);
  std::size_t count = 0;
  for (std::size_t i = 0; i < effects.size(); ++i) count += member[i] ? 1 : 0;
  while (order.size() < count) {
    std::size_t next = effects.size();
    for (std::size_t i = 0; i < effects.size() && next == effects.size(); ++i)
      if (member[i] && !placed[i] && waiting[i] == 0) next = i;
    if (next == effects.size()) {
      for (std::size_t i = 0; i < effects.size(); ++i)
        if (member[i] && !placed[i]) throw_cycle(effects, edges, placed, i, stage);
    }
    placed[next] = true;
    order.push_back(next);
    for (const Edge& e : edges)
      if (e.from == next) --waiting[e.to];
  }
  return order;
}

/// The effects of `order` that add to `name` in `stage`, in that order.
std::vector<std::size_t> adders_of(const Accesses& access, const std::vector<std::size_t>& order,
                                   Stage stage, const char* name) {
  std::vector<std::size_t> out;
  for (std::size_t i : order)
    for (const StageAccess& a : access[i])
      if (a.stage == stage)
        for (const auto& f : a.adds)
          if (f == name) out.push_back(i);
  return out;
}

}  // namespace

int phase_index(Stage stage) {
  int s = 0;
  while ((1u << s) != stage) ++s;
  return s;
}

std::vector<std::vector<std::size_t>> order_effects(const std::vector<const Effect*>& effects) {
  Accesses access;
  for (const Effect* e : effects) access.push_back(e->access());
  check_closed(effects, access);
  std::vector<std::vector<std::size_t>> out(kPhaseCount);
  for (int s = 0; s < kPhaseCount; ++s)
    out[s] = order_phase(effects, access, static_cast<Stage>(1u << s));
  // The columns are named in init and filled in PostStep: both must go in one order.
  const auto named =
      adders_of(access, out[phase_index(kStageInit)], kStageInit, field::kSeriesNames);
  const auto filled =
      adders_of(access, out[phase_index(kStagePostStep)], kStagePostStep, field::kSeriesRow);
  for (std::size_t k = 0; k < std::max(named.size(), filled.size()); ++k)
    if (k >= named.size() || k >= filled.size() || named[k] != filled[k]) {
      const std::size_t i = k < filled.size() ? filled[k] : named[k];
      throw std::logic_error(effects[i]->name() + " adds to " + field::kSeriesRow +
                             " in PostStep at another place than it adds to " +
                             field::kSeriesNames + " in init: the columns would not line up");
    }
  return out;
}

}  // namespace shelter
