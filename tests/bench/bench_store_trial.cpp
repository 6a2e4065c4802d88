// The coordinator's own work per trial: reading a runner's
// result off the wire (outcome_from_wire on its JSON text), then claiming the next trial and
// writing the result in one transaction (StudyStore::claim + finish) on a real SQLite file.
// Series of 500 and 5000 rows x 20 columns: a quick preset's and a seed-resolution trial's.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "execution/trial_wire.h"
#include "store/study_store.h"

namespace {

using namespace shelter;

TrialOutcome outcome_with_rows(int rows) {
  TrialOutcome o;
  o.status = shelter::TrialState::Complete;
  o.wall_s = 1500;
  for (int m = 0; m < 30; ++m) o.metrics["metric_" + std::to_string(m)] = 0.5 * m;
  for (int c = 0; c < 20; ++c) o.series_names.push_back("column_" + std::to_string(c));
  for (int r = 0; r < rows; ++r) {
    std::vector<double> row(20);
    for (int c = 0; c < 20; ++c) row[c] = 0.001 * r + c;
    o.series.push_back(std::move(row));
  }
  o.summary_json = R"({"status":"ok"})";
  return o;
}

/// A sweep of `n` stored points (their scenes are placeholders: nothing here runs them).
ResolvedStudy placeholder_study(int n) {
  ResolvedStudy s;
  s.spec.name = "bench";
  s.spec.source = {{"name", "bench"}};
  s.spec_hash = "bench-" + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    TrialPoint p;
    p.number = i;
    p.params = {{"/x", i}};
    p.scene = {{"point", i}};
    p.scene_hash = "scene-" + std::to_string(i);
    s.points.push_back(std::move(p));
  }
  return s;
}

void BM_ResultFromWire(benchmark::State& state) {
  const std::string text =
      outcome_to_wire(outcome_with_rows(static_cast<int>(state.range(0)))).dump();
  for (auto _ : state) benchmark::DoNotOptimize(outcome_from_wire(nlohmann::json::parse(text)));
  state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_ResultFromWire)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_ClaimAndFinish(benchmark::State& state) {
  const int trials = 200;
  const auto db = std::filesystem::temp_directory_path() /
                  ("shelter_bench_store_" + std::to_string(getpid()) + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + suffix);
  StudyStore store(db.string());
  bool created = false;
  const auto id = store.open_study(placeholder_study(trials), created);
  const TrialOutcome outcome = outcome_with_rows(static_cast<int>(state.range(0)));
  double now = 1000;
  int done = 0;
  for (auto _ : state) {
    const auto t = store.claim(id, "bench:1", now, 30);
    if (!t)
      state.SkipWithError("ran out of trials");
    else
      store.finish(t->id, "bench:1", outcome, now += 1);
    ++done;
  }
  state.counters["trials"] = done;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + suffix);
}
BENCHMARK(BM_ClaimAndFinish)->Arg(500)->Arg(5000)->Iterations(150)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
