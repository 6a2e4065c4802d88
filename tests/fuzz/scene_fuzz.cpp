#include "scene_fuzz.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <thread>
#include <vector>

#include "run/simulation.h"
#include "scene/scene_error.h"
#include "scene/scene_json.h"

namespace shelter::fuzz {

using nlohmann::json;

namespace {

constexpr double kMaxParticles = 30000;  // the generator's size cap: seconds a scene, not hours
constexpr double kBudgetS = 120;         // each scene's time.max_wall_s
constexpr double kIsphShare = 0.25;      // share of the scenes drawn with fluid.scheme isph
constexpr bool kIsphMovingHulls = true;  // isph also for free and moored hulls

struct Rng {
  std::mt19937_64 gen;
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen);
  }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool chance(double p) { return uniform(0, 1) < p; }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(gen); }
};

double round_to(double v, double step) {
  return std::round(v / step) * step;
}

/// One random scene document; may be refused by the parser (the caller draws again).
json random_scene(Rng& r, int index) {
  const double lx = round_to(r.uniform(0.6, 1.6), 0.01);
  const double wy = round_to(r.uniform(0.12, 0.6), 0.01);
  const double hz = round_to(r.uniform(0.15, 0.35), 0.01);
  const double dp = round_to(r.log_uniform(0.012, 0.06), 0.0005);
  const double h_over_dp = std::vector<double>{1.3, 1.3, 1.5, 1.73, 2.0}[r.pick(5)];
  const bool periodic_y = r.chance(0.25);
  json walls = json::array({"x-", "z-"});
  if (!periodic_y) {
    walls.push_back("y-");
    walls.push_back("y+");
  }
  const bool outflow = r.chance(0.5);
  if (!outflow) walls.push_back("x+");
  json domain = {{"min", {0, 0, 0}},
                 {"max", {lx, wy, hz}},
                 {"walls", walls},
                 {"outflow", outflow ? json::array({"x+"}) : json::array()}};
  if (periodic_y) domain["periodic"] = {"y"};

  json columns = json::array();
  const double c1 = round_to(r.uniform(0.1, 0.4) * lx, 0.01);
  const double h1 = round_to(r.uniform(0.05, 0.9) * hz, 0.01);
  json col1 = {{"min", {0, 0, 0}}, {"max", {c1, wy, h1}}};
  if (r.chance(0.3))
    col1["velocity"] = {round_to(r.uniform(-1, 6), 0.1), 0, round_to(r.uniform(-2, 1), 0.1)};
  columns.push_back(col1);
  if (r.chance(0.3)) {  // a second column downstream, perhaps thrown back at the first
    const double x0 = round_to(lx - r.uniform(0.1, 0.3) * lx, 0.01);
    json col2 = {{"min", {x0, 0, 0}}, {"max", {lx, wy, round_to(r.uniform(0.05, 0.8) * hz, 0.01)}}};
    if (r.chance(0.5)) col2["velocity"] = {round_to(r.uniform(-6, 0), 0.1), 0, 0};
    columns.push_back(col2);
  }
  json fluid = {{"artificial_viscosity", round_to(r.uniform(0, 0.1), 0.005)},
                {"density_diffusion", round_to(r.uniform(0, 0.2), 0.01)},
                {"columns", columns}};
  if (r.chance(0.2)) fluid["still_water_depth"] = round_to(r.uniform(0.2, 1.5) * dp, 0.001);

  json scene = {{"name", "fuzz_" + std::to_string(index)},
                {"description", "random scene of the fuzzer (tests/fuzz)"},
                {"domain", domain},
                {"fluid", fluid},
                {"resolution",
                 {{"dp", dp},
                  {"h_over_dp", h_over_dp},
                  {"cfl", round_to(r.uniform(0.05, 0.5), 0.01)},
                  {"precision", r.chance(0.85) ? "single" : "double"}}},
                {"time",
                 {{"end", round_to(r.uniform(0.05, 0.25), 0.01)},
                  {"output_every", 0.005},
                  {"max_wall_s", kBudgetS}}},
                {"output", {{"vtk_every", 0}}}};
  if (r.chance(0.25)) {  // a fixed box on the floor in the flow
    const double x0 = round_to(r.uniform(0.45, 0.8) * lx, 0.01);
    scene["obstacles"] = {
        {{"min", {x0, round_to(r.uniform(0, 0.4) * wy, 0.01), 0}},
         {"max",
          {x0 + round_to(r.uniform(0.03, 0.15), 0.01), round_to(r.uniform(0.6, 1.0) * wy, 0.01),
           round_to(r.uniform(0.02, 0.5) * hz, 0.01)}}}};
  }
  if (index % 4 != 3) {  // a shelter in three scenes of four (by index: a redraw keeps it)
    const double length = round_to(r.uniform(0.12, 0.35) * lx, 0.005);
    const double breadth = round_to(r.uniform(0.04, 0.6) * wy, 0.005);
    const double height = round_to(r.uniform(0.02, 0.12), 0.001);
    // fixed, free and moored in turn by scene index: every short stream covers all three
    const int support = index % 3;
    const double dp_body = round_to(std::max(dp / 4, r.uniform(0.2, 0.6) * dp), 0.0005);
    scene["resolution"]["dp_body"] = dp_body;
    const double density = r.log_uniform(150, 900);  // kg/m^3 of the hull's box
    json shelter = {
        {"hull",
         {{"length", length},
          {"breadth", breadth},
          {"height", height},
          {"bow",
           {{"length", round_to(r.uniform(0, 0.45), 0.01)},
            {"exponent", round_to(r.uniform(0.5, 4), 0.1)}}},
          {"stern",
           {{"length", round_to(r.uniform(0, 0.45), 0.01)},
            {"exponent", round_to(r.uniform(0.5, 4), 0.1)}}}}},
        {"position",
         {round_to(r.uniform(0.5, 0.85) * lx, 0.01), round_to(r.uniform(0.3, 0.7) * wy, 0.01)}},
        {"mass", round_to(density * length * breadth * height, 0.001)},
        {"support", std::vector<std::string>{"fixed", "free", "moored"}[support]}};
    if (r.chance(0.2)) shelter["heading_deg"] = round_to(r.uniform(-30, 30), 1);
    scene["shelter"] = shelter;
    if (support == 2) {
      scene["mooring"] = {{"layout", r.chance(0.6) ? "corners4" : "corners4+sides2"},
                          {"line_length", round_to(r.uniform(0.05, 0.25), 0.01)},
                          {"stiffness", round_to(r.log_uniform(30, 3e5), 1)},
                          {"elements_per_line", 6 + r.pick(15)},
                          {"slack", round_to(r.uniform(-0.05, 0.2), 0.01)}};
      if (r.chance(0.2)) scene["mooring"]["breaking_strain"] = round_to(r.uniform(0.05, 0.5), 0.01);
    }
  }
  // The incompressible scheme in about one scene of four (drawn last, so the rest of the
  // scene is the one the stream drew before isph existed); it runs in double precision.
  const bool moving = scene.contains("shelter") && scene["shelter"]["support"] != "fixed";
  if ((kIsphMovingHulls || !moving) && r.chance(kIsphShare)) {
    scene["fluid"]["scheme"] = "isph";
    scene["resolution"]["precision"] = "double";
  } else {
    // Named, since a scene with a shelter that names none runs isph.
    scene["fluid"]["scheme"] = "wcsph";
  }
  return scene;
}

}  // namespace

DrawnScene draw_scene(std::uint64_t seed, int index) {
  Rng r{std::mt19937_64(seed * 1000003ULL + static_cast<std::uint64_t>(index))};
  DrawnScene d;
  for (int attempt = 0; attempt < 500; ++attempt) {
    json doc = random_scene(r, index);
    try {
      const Scene s = parse_scene(doc, SceneLimits{kMaxParticles});
      (void)s;
      d.scene = std::move(doc);
      return d;
    } catch (const InputError& e) {
      if (d.refused++ == 0 && !e.problems().empty())
        d.first_refusal = e.problems().front().path + ": " + e.problems().front().message;
    }
  }
  throw std::runtime_error("no valid scene in 500 draws of seed " + std::to_string(seed) +
                           " index " + std::to_string(index) + "; first refusal " +
                           d.first_refusal);
}

namespace {

/// The child's side: run, check, write one JSON line to `fd`.
[[noreturn]] void child_run(const json& doc, int threads, int fd) {
  json out;
  try {
    const Scene s = parse_scene(doc, SceneLimits::unlimited());
    RunOptions opt;
    opt.threads = threads;
    const RunResult r = run_scene(s, opt);
    out["status"] = status_name(r.status);
    out["reason"] = r.reason;
    out["wall_s"] = r.wall_s;
    out["steps"] = r.steps;
    out["particles"] = static_cast<double>(r.particles.fluid + r.particles.wall + r.particles.body);
    out["leaked"] = r.particles.leaked;
    long nonfinite = 0;
    std::string first;
    for (const auto& row : r.series)
      for (std::size_t c = 0; c < row.size(); ++c)
        if (!std::isfinite(row[c]) && nonfinite++ == 0)
          first = (c < r.series_names.size() ? r.series_names[c] : "?") +
                  " at row t = " + std::to_string(row.empty() ? 0.0 : row[0]);
    for (const auto& [k, v] : r.metrics)
      if (!std::isfinite(v) && nonfinite++ == 0) first = "metric " + k;
    out["nonfinite"] = nonfinite;
    out["nonfinite_first"] = first;
    const auto& n = r.particles;
    out["mass_ok"] = n.fluid_final + n.removed_by_outflow + n.left_domain + n.leaked == n.fluid;
    out["series_rows"] = r.series.size();
  } catch (const std::exception& e) {
    out = {{"status", "exception"}, {"reason", e.what()}};
  }
  const std::string line = out.dump() + "\n";
  ssize_t written = 0;
  while (written < static_cast<ssize_t>(line.size())) {
    const ssize_t w = ::write(fd, line.data() + written, line.size() - written);
    if (w <= 0) break;
    written += w;
  }
  ::close(fd);
  ::_exit(0);
}

}  // namespace

FuzzOutcome run_in_child(const json& scene, int threads, double limit_s) {
  FuzzOutcome o;
  int fds[2];
  if (::pipe(fds) != 0) {
    o.status = "harness";
    o.problem = "pipe() failed";
    return o;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    child_run(scene, threads, fds[1]);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    o.status = "harness";
    o.problem = "fork() failed";
    return o;
  }
  std::string text;
  int wstatus = 0;
  bool done = false;
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (!done) {
    const pid_t w = ::waitpid(pid, &wstatus, WNOHANG);
    if (w == pid) done = true;
    if (!done && elapsed() > limit_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &wstatus, 0);
      ::close(fds[0]);
      o.status = "hang";
      o.problem = "still running after " + std::to_string(limit_s) + " s (killed)";
      o.wall_s = elapsed();
      return o;
    }
    if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  o.wall_s = elapsed();
  if (WIFSIGNALED(wstatus)) {
    o.status = "crash";
    o.problem = "killed by signal " + std::to_string(WTERMSIG(wstatus));
    return o;
  }
  const json r = json::parse(text, nullptr, false);
  if (r.is_discarded() || !r.is_object()) {
    o.status = "crash";
    o.problem = "the child exited without a result (exit status " +
                std::to_string(WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1) + ")";
    return o;
  }
  o.status = r.value("status", "");
  o.reason = r.value("reason", "");
  o.steps = r.value("steps", 0L);
  o.particles = r.value("particles", 0.0);
  o.leaked = r.value("leaked", 0L);
  if (o.status == "exception")
    o.problem = "the solver threw: " + o.reason;
  else if (o.status != "ok" && o.status != "unstable")
    o.problem = "ended " + o.status + (o.reason.empty() ? "" : ": " + o.reason);
  else if (o.status == "unstable" && o.reason.empty())
    o.problem = "unstable without a reason";
  else if (r.value("nonfinite", 0L) > 0)
    o.problem = std::to_string(r.value("nonfinite", 0L)) + " non-finite outputs, the first " +
                r.value("nonfinite_first", std::string());
  else if (!r.value("mass_ok", false))
    o.problem = "fluid particles do not add up (kept + removed + left + leaked != initial)";
  else if (r.value("series_rows", 0) == 0)
    o.problem = "no series rows";
  o.passed = o.problem.empty();
  return o;
}

json shrink(const json& scene, const FuzzOutcome& failure, int threads, double limit_s,
            int max_runs) {
  using Step = std::function<bool(json&)>;  // false: does not apply to this scene
  const std::vector<std::pair<std::string, Step>> steps = {
      {"drop the mooring (fixed support)",
       [](json& s) {
         if (!s.contains("mooring")) return false;
         s.erase("mooring");
         s["shelter"]["support"] = "fixed";
         return true;
       }},
      {"wcsph scheme",
       [](json& s) {
         if (s["fluid"].value("scheme", "wcsph") == "wcsph") return false;
         s["fluid"]["scheme"] = "wcsph";
         return true;
       }},
      {"drop the shelter",
       [](json& s) {
         if (!s.contains("shelter")) return false;
         s.erase("shelter");
         s.erase("mooring");
         if (s["resolution"].contains("dp_body")) s["resolution"].erase("dp_body");
         return true;
       }},
      {"drop the obstacles", [](json& s) { return s.erase("obstacles") > 0; }},
      {"drop the second column",
       [](json& s) {
         auto& c = s["fluid"]["columns"];
         if (c.size() < 2) return false;
         c.erase(c.size() - 1);
         return true;
       }},
      {"drop the still water", [](json& s) { return s["fluid"].erase("still_water_depth") > 0; }},
      {"columns at rest",
       [](json& s) {
         bool any = false;
         for (auto& c : s["fluid"]["columns"]) any = c.erase("velocity") > 0 || any;
         return any;
       }},
      {"CFL 0.2",
       [](json& s) {
         if (s["resolution"]["cfl"] == 0.2) return false;
         s["resolution"]["cfl"] = 0.2;
         return true;
       }},
      {"h/dp 1.3",
       [](json& s) {
         if (s["resolution"]["h_over_dp"] == 1.3) return false;
         s["resolution"]["h_over_dp"] = 1.3;
         return true;
       }},
      {"single precision",
       [](json& s) {
         if (s["resolution"]["precision"] == "single" || s["fluid"].value("scheme", "") == "isph")
           return false;
         s["resolution"]["precision"] = "single";
         return true;
       }},
      {"half the end time",
       [](json& s) {
         const double end = s["time"]["end"].get<double>();
         if (end < 0.02) return false;
         s["time"]["end"] = round_to(end / 2, 0.001);
         return true;
       }},
      {"1.5x the spacing",
       [](json& s) {
         s["resolution"]["dp"] = round_to(1.5 * s["resolution"]["dp"].get<double>(), 0.0005);
         return true;
       }},
  };
  json best = scene;
  int runs = 0;
  for (bool changed = true; changed && runs < max_runs;) {
    changed = false;
    for (const auto& [what, step] : steps) {
      if (runs >= max_runs) break;
      json candidate = best;
      if (!step(candidate)) continue;
      try {
        (void)parse_scene(candidate, SceneLimits::unlimited());
      } catch (const InputError&) {
        continue;  // the simpler scene is not valid: keep the step out
      }
      ++runs;
      const FuzzOutcome o = run_in_child(candidate, threads, limit_s);
      if (!o.passed && o.status == failure.status) {
        std::fprintf(stderr, "  shrink: %s: still fails (%s)\n", what.c_str(), o.problem.c_str());
        best = std::move(candidate);
        changed = true;
      }
    }
  }
  return best;
}

}  // namespace shelter::fuzz
