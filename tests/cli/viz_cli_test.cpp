// `jl2p plot trajectory` and `jl2p render` as a user runs them: pictures and pages written,
// existing files kept, one-line errors, and the viewer page working in headless Chromium.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "human_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;
using testing::is_one_error_line;
using testing::run_jl2p;

bool is_png(const std::filesystem::path& path) {
  return std::filesystem::exists(path) && read_file(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

// The first program on PATH with one of `names`, or empty.
std::filesystem::path find_program(std::initializer_list<const char*> names) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    for (const char* name : names) {
      const std::filesystem::path candidate = std::filesystem::path(dir) / name;
      if (std::filesystem::exists(candidate)) return candidate;
    }
  }
  return {};
}

class VizCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write_motion_file(dir_ / "walk.csv", testing::walk(3.0, 12.5), Overwrite::kRefuse);
    write_motion_file(dir_ / "turn.json", testing::walk(3.0, 12.5, 1000.0, 0.5),
                      Overwrite::kRefuse);
    write_motion_file(dir_ / "wave.json", testing::arm_wave(3.0, 12.5), Overwrite::kRefuse);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  testing::TempDir dir_;
};

TEST_F(VizCli, PlotTrajectoryDrawsOneColumnPerMotion) {
  const auto r = run_jl2p(
      {"plot", "trajectory", path("walk.csv"), path("turn.json"), "--out", path("paths.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + path("paths.png")));
  EXPECT_TRUE(is_png(path("paths.png")));
  const auto svg = run_jl2p({"plot", "trajectory", path("walk.csv"), "--label", "ground truth",
                             "--out", path("paths.svg")});
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  EXPECT_THAT(read_file(path("paths.svg")), HasSubstr("<svg"));
}

TEST_F(VizCli, PlotJointsDrawsATrajectoryWithTheRobotsLimits) {
  ASSERT_EQ(run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                      path("walk_traj.csv")})
                .exit_code,
            0);
  const auto r = run_jl2p({"plot", "joints", path("walk_traj.csv"), "--robot", "humanoid_20dof",
                           "--joints", "base_x,r_knee", "--out", path("joints.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + path("joints.png") + " (2 joints)"));
  EXPECT_TRUE(is_png(path("joints.png")));
  // The robot's mapping file, like its name, keeps the base's joints a trajectory holds.
  const auto mapping =
      run_jl2p({"plot", "joints", path("walk_traj.csv"), "--robot",
                std::string(JL2P_ROBOTS_DIR) + "/humanoid_20dof_mapping.yaml", "--joints",
                "base_x,r_knee", "--out", path("joints_of_mapping.png")});
  ASSERT_EQ(mapping.exit_code, 0) << mapping.err;
  EXPECT_TRUE(is_png(path("joints_of_mapping.png")));
  // A joint the trajectory lacks, a robot without the trajectory's joints: one line, no picture.
  const auto missing = run_jl2p(
      {"plot", "joints", path("walk_traj.csv"), "--joints", "tail", "--out", path("x.png")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(missing));
  EXPECT_THAT(missing.err, HasSubstr("--joints: joint 'tail' is not in the trajectory (it has "
                                     "base_x, base_y, base_z"));
  const auto other = run_jl2p(
      {"plot", "joints", path("walk_traj.csv"), "--robot", "so100_arm", "--out", path("x.png")});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("--robot: joint 'base_x' of the trajectory is not a joint of "
                                   "robot 'so100_arm'"));
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

TEST_F(VizCli, PlotTrajectoryKeepsAnExistingPictureUnlessForced) {
  ASSERT_EQ(run_jl2p({"plot", "trajectory", path("walk.csv"), "--out", path("p.png")}).exit_code,
            0);
  const std::string before = read_file(path("p.png"));
  const auto refused = run_jl2p({"plot", "trajectory", path("turn.json"), "--out", path("p.png")});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(refused));
  EXPECT_THAT(refused.err, HasSubstr("p.png"));
  EXPECT_EQ(read_file(path("p.png")), before);
  const auto forced =
      run_jl2p({"plot", "trajectory", path("turn.json"), "--out", path("p.png"), "--force"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(read_file(path("p.png")), before);
}

TEST_F(VizCli, PlotTrajectoryBadInputsAreOneLineErrors) {
  const auto ext = run_jl2p({"plot", "trajectory", path("walk.csv"), "--out", path("p.jpg")});
  EXPECT_EQ(ext.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(ext));
  EXPECT_THAT(ext.err, HasSubstr("p.jpg: unknown picture type '.jpg'; use .png, .svg or .pdf"));
  const auto missing = run_jl2p({"plot", "trajectory", path("nope.csv"), "--out", path("p.png")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(missing));
  EXPECT_THAT(missing.err, HasSubstr("nope.csv"));
  EXPECT_FALSE(std::filesystem::exists(path("p.jpg")));
  EXPECT_FALSE(std::filesystem::exists(path("p.png")));

  // A label that is not text, and more motions than one picture holds: exit 2 naming them.
  const auto label = run_jl2p({"plot", "trajectory", path("walk.csv"), "--out", path("p.png"),
                               "--label", "bad \xff label"});
  EXPECT_EQ(label.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(label));
  EXPECT_THAT(label.err, HasSubstr("--label: byte 4 is not valid UTF-8 text"));
  std::vector<std::string> many = {"plot", "trajectory"};
  for (int i = 0; i < 200; ++i) many.push_back(path("walk.csv"));
  many.insert(many.end(), {"--out", path("p.png")});
  const auto crowded = run_jl2p(many);
  EXPECT_EQ(crowded.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(crowded));
  EXPECT_THAT(crowded.err, HasSubstr("200 columns x 1 rows: at most 100 of each in one picture"));
  EXPECT_FALSE(std::filesystem::exists(path("p.png")));
}

TEST_F(VizCli, RenderWritesThePageAndTheContactSheet) {
  const auto r = run_jl2p({"render", path("wave.json"), "--out", path("wave.html"), "--sheet",
                           path("wave.png"), "--key-frames", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(path("wave.png")));
  const std::string page = read_file(path("wave.html"));
  EXPECT_THAT(page, HasSubstr("<!DOCTYPE html>"));
  EXPECT_THAT(page, HasSubstr("\"title\":\"wave.json\""));
  EXPECT_THAT(page, HasSubstr("\"robot\":null"));
}

TEST_F(VizCli, RenderRefusesExistingOutputsAndBadNamesBeforeWritingAnything) {
  { std::ofstream(path("taken.png")) << "mine"; }
  const auto taken =
      run_jl2p({"render", path("walk.csv"), "--out", path("v.html"), "--sheet", path("taken.png")});
  EXPECT_EQ(taken.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(taken));
  EXPECT_THAT(taken.err, HasSubstr("taken.png: exists; pass --force to replace it"));
  EXPECT_EQ(read_file(path("taken.png")), "mine");
  EXPECT_FALSE(std::filesystem::exists(path("v.html")));

  const auto bad_page =
      run_jl2p({"render", path("walk.csv"), "--out", path("v.png"), "--sheet", path("s.png")});
  EXPECT_EQ(bad_page.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(bad_page));
  EXPECT_THAT(bad_page.err, HasSubstr("v.png: the viewer is an HTML page"));
  EXPECT_FALSE(std::filesystem::exists(path("s.png")));

  const auto nothing = run_jl2p({"render", path("walk.csv")});
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(nothing));
  EXPECT_THAT(nothing.err, HasSubstr("--out"));
}

TEST_F(VizCli, RenderOfASentenceGeneratesWithTheShippedModelOrTheOneGiven) {
  const auto shipped =
      run_jl2p({"render", "a person walks forward", "--out", path("shipped.html")});
  EXPECT_EQ(shipped.exit_code, 0) << shipped.err;
  EXPECT_TRUE(std::filesystem::exists(path("shipped.html")));
  const auto missing = run_jl2p({"render", "a person walks forward", "--model",
                                 path("none.jl2pmodel"), "--out", path("n.html")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(missing));
  EXPECT_THAT(missing.err, HasSubstr("none.jl2pmodel"));
  EXPECT_FALSE(std::filesystem::exists(path("n.html")));
  // A tiny model (one epoch on a small procedural corpus) is enough to exercise the path.
  ASSERT_EQ(run_jl2p({"data", "synth", "--out", path("corpus"), "--count", "40"}).exit_code, 0);
  const auto train = run_jl2p({"train", "--data", path("corpus"), "--out", path("tiny.jl2pmodel"),
                               "--max-epochs", "1", "--hidden", "8", "--max-samples", "16"});
  ASSERT_EQ(train.exit_code, 0) << train.err;
  const auto r = run_jl2p({"render", "a person walks forward", "--model", path("tiny.jl2pmodel"),
                           "--seconds", "2", "--out", path("s.html"), "--sheet", path("s.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(path("s.png")));
  const std::string page = read_file(path("s.html"));
  EXPECT_THAT(page, HasSubstr("\"title\":\"a person walks forward\""));
  EXPECT_THAT(page, HasSubstr("\"fps\":12.5"));
}

// Loads the page with a robot in headless Chromium and reads the page's own check (written
// into #jl2p-selftest): no script or console error, the 3D views not blank, and the picture
// at 60% of the duration differs from the one at time 0.
TEST_F(VizCli, ThePageRunsInHeadlessChromiumWithoutErrorsAndMoves) {
  const std::filesystem::path chromium = find_program({"chromium", "chromium-browser"});
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh)";
  const std::filesystem::path timeout = find_program({"timeout"});  // coreutils
  ASSERT_FALSE(timeout.empty());
  const auto r =
      run_jl2p({"render", path("wave.json"), "--robot",
                JL2P_ROBOTS_DIR "/upper_body_11dof_mapping.yaml", "--out", path("wave.html")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The page's check as headless Chromium leaves it, opened at `url`.
  const auto load = [&](const std::string& url, std::string& dom_out) {
    const auto dom = testing::run_process({timeout.string(), "60", chromium.string(), "--headless",
                                           "--disable-gpu", "--no-sandbox", "--no-first-run",
                                           "--user-data-dir=" + path("chromium-profile"),
                                           "--virtual-time-budget=500", "--dump-dom", url});
    EXPECT_EQ(dom.exit_code, 0) << dom.err;
    dom_out = dom.out;
    const std::string open = "<pre id=\"jl2p-selftest\" hidden=\"\">";
    const std::size_t begin = dom.out.find(open);
    if (begin == std::string::npos) return nlohmann::json();
    const std::size_t start = begin + open.size();
    return nlohmann::json::parse(dom.out.substr(start, dom.out.find("</pre>", start) - start));
  };
  std::string dom;
  const auto check = load("file://" + path("wave.html"), dom);
  ASSERT_TRUE(check.is_object()) << dom.substr(0, 2000);
  EXPECT_TRUE(check["errors"].empty()) << check.dump();
  EXPECT_TRUE(check["ok"].get<bool>()) << check.dump();
  EXPECT_GT(check["drawn_pixels"].get<int>(), 5000) << check.dump();
  EXPECT_TRUE(check["changed"].get<bool>()) << check.dump();
  // The robot is drawn as bodies: one per segment of the 11-DOF upper body's chain.
  EXPECT_GE(check["robot_bodies"].get<int>(), 11) << check.dump();
  EXPECT_EQ(check["start_time"].get<double>(), 0.0) << check.dump();
  // The error banner stayed hidden and empty.
  EXPECT_THAT(dom, HasSubstr("<pre id=\"jl2p-errors\" hidden=\"\"></pre>"));
  // #t=1.5 opens the page paused at 1.5 s.
  const auto seek = load("file://" + path("wave.html") + "#t=1.5", dom);
  ASSERT_TRUE(seek.is_object()) << dom.substr(0, 2000);
  EXPECT_TRUE(seek["errors"].empty()) << seek.dump();
  EXPECT_DOUBLE_EQ(seek["start_time"].get<double>(), 1.5) << seek.dump();
  EXPECT_THAT(seek["clock"].get<std::string>(), HasSubstr("t = 1.50 /")) << seek.dump();
  EXPECT_THAT(dom, HasSubstr(">Play</button>"));  // paused there
}

}  // namespace
}  // namespace jl2p
