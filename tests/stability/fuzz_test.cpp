// Fuzzing the scene space in `make test`: 20 random valid scenes of one fixed
// stream, each run in a child process, each must end ok or unstable with a reason, finite,
// with its fluid accounted for and within its budget. `scripts/fuzz` runs more.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <set>

#include "fuzz/scene_fuzz.h"

namespace {

constexpr unsigned long long kSeed = 20261215;
constexpr int kScenes = 20;

TEST(Fuzz, TwentyRandomScenesEndOkOrUnstableWithAReasonNeverACrashNanOrHang) {
  const char* threads_env = std::getenv("OMP_NUM_THREADS");
  const int threads = threads_env ? std::max(1, std::atoi(threads_env)) : 1;
  int moored = 0, shelters = 0, unstable = 0, isph = 0;
  std::set<std::string> supports;
  for (int i = 0; i < kScenes; ++i) {
    const auto drawn = shelter::fuzz::draw_scene(kSeed, i);
    if (drawn.scene.contains("shelter")) {
      ++shelters;
      supports.insert(drawn.scene["shelter"]["support"].get<std::string>());
    }
    moored += drawn.scene.contains("mooring") ? 1 : 0;
    const bool incompressible = drawn.scene["fluid"].value("scheme", "wcsph") == "isph";
    isph += incompressible ? 1 : 0;
    if (drawn.refused > 0) {  // a refusal names its field
      EXPECT_NE(drawn.first_refusal.find('/'), std::string::npos) << drawn.first_refusal;
    }
    const auto o = shelter::fuzz::run_in_child(drawn.scene, threads, 300);
    unstable += o.status == "unstable" ? 1 : 0;
    std::printf("scene %2d (%s): %s, %.1f s, %.0f particles, %ld steps%s%s\n", i,
                incompressible ? "isph" : "wcsph", o.status.c_str(), o.wall_s, o.particles, o.steps,
                o.reason.empty() ? "" : ", ", o.reason.substr(0, 120).c_str());
    if (!o.passed) {
      const auto minimal = shelter::fuzz::shrink(drawn.scene, o, threads, 300, 12);
      ADD_FAILURE() << "seed " << kSeed << " index " << i << ": " << o.problem
                    << "\nshrunk scene:\n"
                    << minimal.dump(2);
    }
  }
  // the stream covers the space: shelters of each support, moored ones among them
  EXPECT_GE(shelters, 10);
  EXPECT_EQ(supports.size(), 3u);
  EXPECT_GE(moored, 3);
  EXPECT_GE(isph, 2);  // and both fluid schemes
  EXPECT_LT(isph, kScenes / 2);
  std::printf("fuzz: %d scenes, %d with a shelter (%d moored), %d isph, %d unstable\n", kScenes,
              shelters, moored, isph, unstable);
}

TEST(Fuzz, TheSameSeedDrawsTheSameSceneAndAnotherSeedAnother) {
  EXPECT_EQ(shelter::fuzz::draw_scene(kSeed, 3).scene, shelter::fuzz::draw_scene(kSeed, 3).scene);
  EXPECT_NE(shelter::fuzz::draw_scene(kSeed, 3).scene,
            shelter::fuzz::draw_scene(kSeed + 1, 3).scene);
}

}  // namespace
