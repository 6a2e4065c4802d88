// The `shelter` program as a user runs it: exit codes, outputs, and nothing written for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string output;
};

Result shelter(const std::string& args) {
  const std::string log =
      fs::temp_directory_path() / ("shelter_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = std::string(SHELTER_BINARY) + " " + args + " > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("shelter_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const std::string kQuick =
    " --set /resolution/dp=0.005 --set /domain/max/1=0.04 --set /fluid/columns/0/max/1=0.04"
    " --set /probes/0/at/1=0.02 --set /probes/1/at/1=0.02";

TEST(CliRun, WritesSummaryAndSeriesForADamBreak) {
  const fs::path out = fresh_dir("run_ok");
  const Result r = shelter("run dambreak_martin_moyce --out " + out.string() + kQuick +
                           " --set /time/end=0.05 --threads 2 --vtk-every 0.025");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["schema"], 1);
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["threads"], 2);
  EXPECT_GT(summary["particles"]["fluid"].get<int>(), 1000);
  EXPECT_NEAR(summary["sim_time"].get<double>(), 0.05, 1e-9);
  bool vtk_ran = false;
  for (const auto& e : summary["effects"]["ran"]) vtk_ran = vtk_ran || e["name"] == "vtk_output";
  EXPECT_TRUE(vtk_ran);
  EXPECT_TRUE(fs::exists(out / "fluid.pvd"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "fluid_00000.vtp"));
  std::ifstream series(out / "series.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_EQ(header, "t,front_x,residual,p_bottom");
  int rows = 0;
  for (std::string line; std::getline(series, line);) ++rows;
  EXPECT_GE(rows, 25);  // every 2 ms over 50 ms, plus t = 0
  fs::remove_all(out);
}

std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CliRun, AMooredRunWritesTensionsAndSnapshotsOfTheLines) {
  const fs::path out = fresh_dir("run_moored");
  const Result r = shelter("run mooring_hanging_mass --out " + out.string() +
                           " --set /time/end=0.1 --vtk-every 0.05");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary["particles"]["mooring"], 20);
  EXPECT_GT(summary["metrics"]["tension_max"].get<double>(),
            1.0);  // the mass is falling onto its line
  std::ifstream series(out / "series.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_NE(header.find(",tension_1,anchor_tension_1"), std::string::npos) << header;
  // Three snapshots (0, 0.05, 0.1 s) of the 20 line elements (in air the hull has no particles).
  EXPECT_NE(read_text(out / "vtk" / "mooring_00002.vtp").find("NumberOfPoints=\"20\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "vtk" / "body_00000.vtp"));
  EXPECT_NE(read_text(out / "mooring.pvd").find("mooring_00002.vtp"), std::string::npos);
  fs::remove_all(out);
}

TEST(CliRun, BadInputExitsTwoNamesTheFieldAndWritesNothing) {
  const fs::path out = fresh_dir("run_bad");
  Result r =
      shelter("run dambreak_martin_moyce --out " + out.string() + " --set /resolution/cfl=0.9");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/resolution/cfl"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = shelter("run dambreak_martin_moyce --out " + out.string() + " --set /fluid/colour=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/fluid/colour: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = shelter("run dambreak_martin_moyce --out " + out.string() + " --float-build avx1024");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--float-build: 'avx1024'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("portable"), std::string::npos) << "the builds it does run" << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = shelter("run no_such_scene --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("cannot open"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliRun, UnstableRunEndsWithExitThreeAndTheReason) {
  const fs::path out = fresh_dir("run_unstable");
  // A sound speed far below 10 x the flow speed lets the water compress without bound.
  const Result r = shelter("run dambreak_martin_moyce --out " + out.string() + kQuick +
                           " --set /fluid/sound_speed=1.0 --set /time/end=0.2 --threads 2");
  ASSERT_EQ(r.code, 3) << r.output;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "unstable");
  EXPECT_TRUE(summary["reason"].is_string());
  EXPECT_GT(summary["instability"]["step"].get<long>(), 0);
  fs::remove_all(out);
}

TEST(CliRun, PresetsListsTheScenes) {
  const Result r = shelter("presets");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("dambreak_martin_moyce"), std::string::npos);
  EXPECT_NE(r.output.find("hydrostatic"), std::string::npos);
  EXPECT_EQ(r.output.find("invalid"), std::string::npos) << r.output;
}

}  // namespace

// `shelter report yeh-petroff`: a coarse run of the Yeh & Petroff column compared with the
// measured force and velocity. At 4 cm the bore still reaches the column and the probe, so every
// figure is found; what it is worth at real spacings is docs/validation.md's table.
/// Runs the Yeh & Petroff scene with the `--set` options `sets` into `out` and returns the rows
/// of `shelter report yeh-petroff --json` on it (empty when either command failed).
nlohmann::json yeh_petroff_rows(const fs::path& out, const std::string& sets) {
  Result r = shelter("run yeh_petroff " + sets + " --threads 2 --quiet --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  if (r.code != 0) return nlohmann::json::array();
  r = shelter("report yeh-petroff " + out.string() + " --json");
  EXPECT_EQ(r.code, 0) << r.output;
  return r.code == 0 ? nlohmann::json::parse(r.output) : nlohmann::json::array();
}

TEST(CliReport, YehPetroffComparesARunWithTheMeasuredBoreAndNamesWhatIsMissing) {
  const fs::path out = fresh_dir("yeh_petroff");
  const auto rows = yeh_petroff_rows(
      out, "--set /resolution/dp=0.04 --set /resolution/dp_body=0.02 --set /time/end=0.75");
  ASSERT_EQ(rows.size(), 1u);
  const auto& row = rows[0];
  std::printf(
      "yeh-petroff at 4 cm: peak raw %.1f / 10 ms %.1f N (measured %.1f), plateau %.2f N "
      "(measured %.2f), offset %.0f ms, arrival %.3f s, velocity RMS %.0f%%\n",
      row["peak_raw"].get<double>(), row["peak_10ms"].get<double>(),
      row["peak_measured"].get<double>(), row["plateau"].get<double>(),
      row["plateau_measured"].get<double>(), 1000 * row["offset_s"].get<double>(),
      row["arrival_s"].get<double>(), 100 * row["velocity_rms"].get<double>());
  EXPECT_NEAR(row["peak_measured"].get<double>(), 33.1, 0.1);
  EXPECT_NEAR(row["plateau_measured"].get<double>(), 18.25, 0.05);
  EXPECT_GE(row["peak_raw"].get<double>(), row["peak_10ms"].get<double>());
  EXPECT_GE(row["peak_10ms"].get<double>(), row["peak_20ms"].get<double>());
  // The bore of a 0.3 m column reaches the probe at about 2 m/s some 0.2-0.3 s after release.
  EXPECT_GT(row["arrival_s"].get<double>(), 0.15);
  EXPECT_LT(row["arrival_s"].get<double>(), 0.35);
  EXPECT_GT(row["plateau"].get<double>(), 0.0);
  EXPECT_GT(row["velocity_points"].get<int>(), 50);
  EXPECT_EQ(row["scheme"], "isph");  // the default of a scene with a shelter
  // A series row short of its columns is named by its line, not read as zeros.
  std::ofstream(out / "series.csv", std::ios::app) << "0.9,1\n";
  Result r = shelter("report yeh-petroff " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("values for"), std::string::npos) << r.output;
  // A folder without a run, and a measurement folder without the data, are named.
  r = shelter("report yeh-petroff " + (out / "nothing").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("summary.json: cannot be read"), std::string::npos) << r.output;
  r = shelter("report yeh-petroff " + out.string() + " --data " + (out / "nothing").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--data:"), std::string::npos) << r.output;
  fs::remove_all(out);
}

// The one load on a structure checked against a measurement: the Yeh & Petroff column under
// ISPH at 2 cm, the spacing at which its plateau first meets the 10% target (docs/validation.md
// section 10: +8% there, +16% at 2.5 cm, +3% at 1.5 cm). Run to 0.7 s, just past the plateau
// window once the fitted offset (about -66 ms) is applied. The impact peak and the probe velocity
// miss their targets at this spacing and differ between runs that differ only in the thread
// count and the end time (10 ms peak 42.7 N on one thread to 1.5 s, 59.6 N on two to 0.7 s,
// against 33.1 N; velocity 27% and 20%): printed, not asserted.
TEST(YehPetroffValidation, IsphAtTwoCentimetresHoldsThePlateauWithinTenPercentOfTheMeasurement) {
  const fs::path out = fresh_dir("yeh_petroff_isph");
  const auto rows = yeh_petroff_rows(
      out, "--set /fluid/scheme=isph --set /resolution/dp=0.02 --set /time/end=0.7");
  ASSERT_EQ(rows.size(), 1u);
  const auto& row = rows[0];
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const double plateau = row["plateau"].get<double>(),
               measured = row["plateau_measured"].get<double>();
  const double share = summary["metrics"]["hull_contact_impulse_ratio"].get<double>();
  std::printf(
      "yeh-petroff isph 2 cm: plateau %.2f N against %.2f N (%+.1f%%), 10 ms peak %.1f N "
      "against %.1f N, velocity RMS %.0f%%, offset %.0f ms, safeguard %.1f%% of the impulse\n",
      plateau, measured, 100 * (plateau / measured - 1), row["peak_10ms"].get<double>(),
      row["peak_measured"].get<double>(), 100 * row["velocity_rms"].get<double>(),
      1000 * row["offset_s"].get<double>(), 100 * share);
  EXPECT_EQ(row["scheme"], "isph");
  EXPECT_NEAR(plateau / measured, 1.0, 0.10);
  // The force rises 49-83 ms before the measured one in every run so far; a shift outside
  // 0-150 ms would mean the bore or the clock has changed.
  EXPECT_LT(row["offset_s"].get<double>(), 0.0);
  EXPECT_GT(row["offset_s"].get<double>(), -0.15);
  // The safeguard carried 8.8% of the impulse here; a boundary that lets more through shows.
  EXPECT_LT(share, 0.12);
  fs::remove_all(out);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// A design tsunami at full scale, end to end: `run --db` calibrates its column from runs of the
// scene and keeps the calibration in the store; the run reads the target within 5% at the toe
// gauge; a second run takes the column from the store and runs nothing more first.
TEST(CliRun, ADesignTsunamiIsCalibratedOnceInItsStoreAndTheRunReadsItsTarget) {
  const fs::path dir = fresh_dir("tsunami");
  fs::create_directories(dir);
  const std::string db = (dir / "store.sqlite").string();
  const std::string scene =
      "run paper_rect_fixed_quick --threads 2 --quiet --set /scale/lambda=50"
      " --set '/tsunami={\"depth_m\":4.0,\"speed_mps\":7.0}'";
  const Result first = shelter(scene + " --db " + db + " --out " + (dir / "a").string());
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("calibrate 2"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("tsunami   calibrated"), std::string::npos) << first.output;
  const auto m = read_json(dir / "a" / "summary.json")["metrics"];
  EXPECT_LT(std::fabs(m["h2_error"].get<double>()), 0.05);
  EXPECT_LT(std::fabs(m["u2_error"].get<double>()), 0.05);
  EXPECT_NEAR(m["full_h2_target_m"].get<double>(), 4.0, 1e-9);
  const auto column = read_json(dir / "a" / "scene.json")["tsunami"]["column"];
  EXPECT_GT(column["height_m"].get<double>(), 0);

  const Result second = shelter(scene + " --db " + db + " --out " + (dir / "b").string());
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("from the store"), std::string::npos) << second.output;
  EXPECT_EQ(read_json(dir / "b" / "scene.json")["tsunami"]["column"], column);
  EXPECT_NEAR(read_json(dir / "b" / "summary.json")["metrics"]["h2"].get<double>(),
              m["h2"].get<double>(), 1e-3 * m["h2"].get<double>());

  // Without a store the run is Ritter's first guess, and says so.
  const Result plain = shelter(scene + " --out " + (dir / "c").string());
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_NE(plain.output.find("first guess"), std::string::npos) << plain.output;
  EXPECT_FALSE(read_json(dir / "c" / "scene.json")["tsunami"].contains("column"));
  // A target the channel cannot make is refused, naming /tsunami, and nothing is written.
  const Result beyond = shelter(
      "run paper_rect_fixed_quick --threads 2 --quiet --set /scale/lambda=50"
      " --set '/tsunami={\"depth_m\":2.0,\"speed_mps\":12.0}' --db " +
      db + " --out " + (dir / "d").string());
  EXPECT_EQ(beyond.code, 2) << beyond.output;
  EXPECT_NE(beyond.output.find("error: /tsunami: the calibration did not reach"), std::string::npos)
      << beyond.output;
  EXPECT_FALSE(fs::exists(dir / "d" / "summary.json"));
  fs::remove_all(dir);
}
