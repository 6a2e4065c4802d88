// `scripts/fuzz --count N --seed S`: draws N random valid scenes of stream S, runs each in a
// child process and reports every one that crashes, hangs, goes non-finite, loses mass, runs
// past its budget or ends unstable without a reason, with the seed, the index and a shrunk
// scene that still fails. Exit status 1 when any fails.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "scene_fuzz.h"

namespace {

struct Args {
  int count = 100;
  unsigned long long seed = 1;
  int first = 0;
  int threads = 1;
  double limit_s = 300;
  bool shrink = true;
  int print = -1;  // print this scene's JSON and stop
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const bool has_value = i + 1 < argc;
    if (k == "--count" && has_value)
      a.count = std::atoi(argv[++i]);
    else if (k == "--seed" && has_value)
      a.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (k == "--first" && has_value)
      a.first = std::atoi(argv[++i]);
    else if (k == "--threads" && has_value)
      a.threads = std::atoi(argv[++i]);
    else if (k == "--limit-s" && has_value)
      a.limit_s = std::atof(argv[++i]);
    else if (k == "--no-shrink")
      a.shrink = false;
    else if (k == "--print" && has_value)
      a.print = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: shelter_fuzz [--count N] [--seed S] [--first I] [--threads T] "
                   "[--limit-s L] [--no-shrink] [--print I]\nerror: %s: unknown or missing value\n",
                   k.c_str());
      return false;
    }
  }
  if (a.count < 1 || a.threads < 1 || !(a.limit_s > 0) || a.first < 0) {
    std::fprintf(stderr, "error: --count, --threads must be >= 1, --limit-s > 0, --first >= 0\n");
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) return 2;
  if (a.print >= 0) {
    std::printf("%s\n", shelter::fuzz::draw_scene(a.seed, a.print).scene.dump(2).c_str());
    return 0;
  }
  std::map<std::string, int> by_status;
  int failed = 0, refused = 0, leaky = 0;
  double wall = 0, slowest = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = a.first; i < a.first + a.count; ++i) {
    const auto drawn = shelter::fuzz::draw_scene(a.seed, i);
    refused += drawn.refused;
    const auto o = shelter::fuzz::run_in_child(drawn.scene, a.threads, a.limit_s);
    ++by_status[o.status];
    wall += o.wall_s;
    slowest = std::max(slowest, o.wall_s);
    leaky += o.leaked > 0 ? 1 : 0;
    std::printf("scene %4d  %-8s %6.1f s  %6.0f particles  %6ld steps%s%s%s%s\n", i,
                o.status.c_str(), o.wall_s, o.particles, o.steps,
                o.leaked > 0 ? ("  leaked " + std::to_string(o.leaked)).c_str() : "",
                o.reason.empty() ? "" : "  reason: ", o.reason.substr(0, 160).c_str(),
                o.passed ? "" : ("  FAILED: " + o.problem).c_str());
    std::fflush(stdout);
    if (o.passed) continue;
    ++failed;
    std::printf("  seed %llu index %d: %s\n", a.seed, i, o.problem.c_str());
    const auto minimal =
        a.shrink ? shelter::fuzz::shrink(drawn.scene, o, a.threads, a.limit_s) : drawn.scene;
    std::printf("  %s scene:\n%s\n", a.shrink ? "shrunk" : "failing", minimal.dump(2).c_str());
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("fuzz seed %llu scenes %d..%d: %d failed;", a.seed, a.first, a.first + a.count - 1,
              failed);
  for (const auto& [s, n] : by_status) std::printf(" %s %d,", s.c_str(), n);
  std::printf(
      " %d draws refused by the parser (drawn again), %d scenes with leaked particles; "
      "runs %.0f s (slowest %.1f s), %.0f s in all\n",
      refused, leaky, wall, slowest, total);
  return failed > 0 ? 1 : 0;
}
