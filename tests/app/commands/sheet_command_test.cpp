// The sheet and run commands, run as a user runs them: the files they write, byte-identical
// PNGs on one machine, bad input and options, and the bundled sample.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "app/commands/run_command.h"
#include "core/util/errors.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 256;  // panel size for the tests: small and quick

std::string data(const std::string& name) { return std::string(DKGRASP_TEST_DATA) + "/" + name; }

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dkgrasp_sheet_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs the dkgrasp binary with `args` in `cwd`; returns its exit code. Output goes to a log
// file beside the working folder, printed on failure by the caller.
int dkgrasp(const std::string& args, const fs::path& cwd, std::string* log = nullptr) {
  const fs::path log_file = cwd.parent_path() / (cwd.filename().string() + ".log");
  const std::string command = "cd '" + cwd.string() + "' && '" + std::string(DKGRASP_BINARY) +
                              "' " + args + " > '" + log_file.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  if (log) {
    std::ifstream in(log_file);
    std::stringstream text;
    text << in.rdbuf();
    *log = text.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

const std::vector<std::string> kPanelNames = {"01-input",
                                              "02-model",
                                              "03-votes",
                                              "04-kernels-sphere",
                                              "05-kernel-regions",
                                              "06-cone-curvature-2",
                                              "07-cone-curvature-5",
                                              "08-cone-curvature-10",
                                              "09-safety-wavefronts",
                                              "10-best-grasp",
                                              "11-kernel-pairs",
                                              "12-ranking"};

TEST(SheetCommand, WritesTwelvePanelsTheSheetCandidatesAndTheAnalysis) {
  const fs::path work = freshDir("files");
  std::string log;
  ASSERT_EQ(
      dkgrasp("sheet '" + data("box_25mm.stl") + "' -o out --size 256 --candidates 3", work, &log),
      0)
      << log;
  const fs::path out = work / "out";

  std::set<std::string> panels;
  for (const auto& entry : fs::directory_iterator(out / "panels"))
    panels.insert(entry.path().filename().string());
  std::set<std::string> expected;
  for (const std::string& name : kPanelNames) expected.insert(name + ".png");
  EXPECT_EQ(panels, expected);

  int panel_height = 0;
  for (const std::string& name : kPanelNames) {
    const cv::Mat panel = cv::imread((out / "panels" / (name + ".png")).string());
    ASSERT_FALSE(panel.empty()) << name;
    EXPECT_EQ(panel.cols, kSize) << name;
    EXPECT_GT(panel.rows, kSize) << name << ": no title bar";
    EXPECT_LT(panel.rows, 1.2 * kSize) << name;
    if (panel_height == 0) panel_height = panel.rows;
    EXPECT_EQ(panel.rows, panel_height) << name << ": panels of one sheet have one size";
  }
  // Four columns of full-size panels (256 px needs no downscaling), 12 px apart, 24 px margins,
  // three rows under the header.
  const cv::Mat sheet = cv::imread((out / "sheet.png").string());
  ASSERT_FALSE(sheet.empty());
  EXPECT_EQ(sheet.cols, 2 * 24 + 4 * kSize + 3 * 12);
  EXPECT_GT(sheet.rows, 2 * 24 + 3 * panel_height + 2 * 12);
  EXPECT_LT(sheet.rows, 2 * 24 + 3 * panel_height + 2 * 12 + 200);

  // The overview: screen size whatever the panels' size.
  const cv::Mat overview = cv::imread((out / "overview.png").string());
  ASSERT_FALSE(overview.empty());
  EXPECT_LE(overview.cols, 1920);
  EXPECT_GT(overview.cols, 1800);

  int candidates = 0;
  for (const auto& entry : fs::directory_iterator(out / "candidates")) {
    ++candidates;
    EXPECT_EQ(cv::imread(entry.path().string()).cols, kSize);
  }
  EXPECT_EQ(candidates, 3);
  for (const char* name : {"rank-01.png", "rank-02.png", "rank-03.png"})
    EXPECT_TRUE(fs::exists(out / "candidates" / name)) << name;

  // analysis.json is what `analyze` writes, but for the times.
  ASSERT_EQ(dkgrasp("analyze '" + data("box_25mm.stl") + "' -o analyzed", work, &log), 0) << log;
  auto json = [](const fs::path& path) {
    nlohmann::json j = nlohmann::json::parse(readBytes(path));
    j.erase("timings_ms");
    if (j.contains("search")) j["search"].erase("ms");
    return j;
  };
  const nlohmann::json patch =
      nlohmann::json::diff(json(out / "analysis.json"), json(work / "analyzed" / "analysis.json"));
  EXPECT_TRUE(patch.empty()) << patch.dump().substr(0, 2000);
  EXPECT_TRUE(fs::exists(out / "model.ply"));
}

TEST(SheetCommand, TwoRunsGiveIdenticalPngBytes) {
  const fs::path work = freshDir("twice");
  std::string log;
  for (const char* dir : {"a", "b"})
    ASSERT_EQ(dkgrasp("sheet '" + data("box_25mm.stl") + "' -o " + dir +
                          " --size 256 --candidates 2 --no-timings",
                      work, &log),
              0)
        << log;
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(work / "a")) {
    if (entry.path().extension() != ".png") continue;
    const fs::path relative = fs::relative(entry.path(), work / "a");
    EXPECT_EQ(readBytes(entry.path()), readBytes(work / "b" / relative)) << relative;
    ++compared;
  }
  EXPECT_EQ(compared, 12 + 2 + 1 + 1) << "panels, candidates, the sheet and the overview";
}

TEST(SheetCommand, BadInputExitsThreeAndCreatesNothing) {
  const fs::path work = freshDir("bad");
  {
    std::ofstream bad(work / "bad.obj");
    bad << "this is not a mesh\n";
  }
  std::string log;
  EXPECT_EQ(dkgrasp("sheet bad.obj -o out", work, &log), 3) << log;
  EXPECT_FALSE(fs::exists(work / "out"));
  EXPECT_EQ(dkgrasp("sheet missing.obj -o out", work, &log), 3) << log;
  EXPECT_FALSE(fs::exists(work / "out"));
  EXPECT_EQ(dkgrasp("run bad.obj -o out", work, &log), 3) << log;
  EXPECT_FALSE(fs::exists(work / "out"));
  EXPECT_FALSE(fs::exists(work / "dkgrasp-out"));
  // Bad options are usage errors (exit 2), found before any work.
  EXPECT_EQ(dkgrasp("sheet '" + data("box_25mm.stl") + "' -o out --size 10", work, &log), 2) << log;
  EXPECT_EQ(dkgrasp("sheet '" + data("box_25mm.stl") + "' -o out --up w", work, &log), 2) << log;
  EXPECT_EQ(dkgrasp("sheet '" + data("box_25mm.stl") + "' -o out --candidates -1", work, &log), 2)
      << log;
  EXPECT_FALSE(fs::exists(work / "out"));
}

TEST(RunCommand, WithoutMeshRunsOnTheBundledSample) {
  const fs::path work = freshDir("run");
  std::string log;
  ASSERT_EQ(dkgrasp("run --size 128 --candidates 1 --level 2", work, &log), 0) << log;
  const fs::path out = work / "dkgrasp-out" / "ycb_006_mustard_bottle";
  EXPECT_TRUE(fs::exists(out / "sheet.png"));
  EXPECT_TRUE(fs::exists(out / "candidates" / "rank-01.png"));
  EXPECT_TRUE(fs::exists(out / "panels" / "12-ranking.png"));
  const nlohmann::json j = nlohmann::json::parse(readBytes(out / "analysis.json"));
  EXPECT_NE(j["input"]["path"].get<std::string>().find(kBundledSample), std::string::npos);
}

TEST(RunCommand, FindsTheBundledSampleAndNamesWhereItLooked) {
  const fs::path sample = findBundledSample(kBundledSample);
  EXPECT_TRUE(fs::is_regular_file(sample)) << sample;
  try {
    findBundledSample("no-such-sample.obj");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("samples"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dk
