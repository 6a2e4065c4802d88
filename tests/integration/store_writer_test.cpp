// One writer: a burst of 100 trials finishing at the same moment on 100 threads,
// all handed to the process's one writing connection, on a real SQLite file: every result is
// stored, whole, and the file is sound.
#include "store/store_writer.h"

#include <gtest/gtest.h>

#include <barrier>
#include <thread>
#include <vector>

#include "support/cli_store_support.h"
#include "support/store_fixtures.h"

namespace {

using shelter::StoreWriter;
using shelter::StudyStore;
using shelter::TrialState;
using shelter::test::query_scalar;

TEST(StoreWriter, AHundredTrialsFinishingTogetherAreAllStoredThroughTheOneWriter) {
  constexpr int kTrials = 100;
  const auto db = shelter::test::fresh_db("writer_burst");
  StoreWriter writer(db.string());
  bool created = false;
  const auto study = writer.with([&](StudyStore& s) {
    return s.open_study(shelter::test::synthetic_study(kTrials), created);
  });
  std::barrier together(kTrials);
  std::vector<int> stored(kTrials, 0);
  std::vector<std::thread> trials;
  for (int i = 0; i < kTrials; ++i)
    trials.emplace_back([&, i] {
      const std::string owner = "burst:" + std::to_string(i);
      const auto t = writer.with([&](StudyStore& s) { return s.claim(study, owner, 1000, 60); });
      shelter::TrialOutcome o;
      o.status = TrialState::Complete;
      o.wall_s = 0.01;
      o.metrics = {{"front_x_max", 0.1 + i}, {"fx_max", 2.0 * i}};
      o.series_names = {"t", "x"};
      o.series = {{0.0, 1.0 * i}, {0.1, 2.0 * i}};
      o.summary_json = "{\"trial\": " + std::to_string(i) + "}";
      together.arrive_and_wait();  // every result comes back at once
      if (t)
        stored[static_cast<std::size_t>(i)] =
            writer.with([&](StudyStore& s) { return s.finish(t->id, owner, o, 1001); });
    });
  for (auto& t : trials) t.join();
  for (int i = 0; i < kTrials; ++i) EXPECT_EQ(stored[static_cast<std::size_t>(i)], 1) << i;
  const auto counts = writer.with([&](StudyStore& s) { return s.counts(study); });
  EXPECT_EQ(counts.complete, kTrials);
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM metrics"), std::to_string(2 * kTrials));
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM series"), std::to_string(kTrials));
  EXPECT_EQ(query_scalar(db, "SELECT count(DISTINCT owner) FROM trials"), std::to_string(kTrials));
  EXPECT_EQ(query_scalar(db, "SELECT count(*) FROM trials WHERE summary_json IS NULL"), "0");
  EXPECT_EQ(query_scalar(db, "PRAGMA integrity_check"), "ok");
}

}  // namespace
