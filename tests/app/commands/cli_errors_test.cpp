// The command line's usage errors, run on the real binary (DKGRASP_BINARY): each exits 2 with
// exactly one line on stderr, nothing on stdout, and no output folder. Also --help and
// --version.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "core/util/errors.h"
#include "tests/app/support/run_binary.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

const std::string kBox = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";

using Outcome = test::BinaryRun;

// Each test gets an empty `parent_` in which `dir_` (the -o folder) does not exist yet.
class CliErrorsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("dkgrasp_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(root_);
    parent_ = root_ / "parent";
    capture_ = root_ / "capture";
    fs::create_directories(parent_);
    fs::create_directories(capture_);
    dir_ = parent_ / "out";
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  Outcome run(const std::vector<std::string>& args) const {
    std::vector<std::string> command{DKGRASP_BINARY};
    command.insert(command.end(), args.begin(), args.end());
    return test::runUnderTimeout(command, parent_.string(), capture_.string());
  }

  // Exit 2, one line on stderr mentioning `mention`, no stdout, nothing written anywhere.
  void expectUsageError(const std::vector<std::string>& args, const std::string& mention) const {
    const Outcome r = run(args);
    ASSERT_TRUE(r.exited()) << "killed by signal " << WTERMSIG(r.status) << ": " << r.err;
    EXPECT_NE(r.code(), 124) << "timed out (a hang)";
    EXPECT_EQ(r.code(), kExitUsage) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_FALSE(r.err.empty() || r.err.back() != '\n') << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(dir_)) << "the output folder was created";
    EXPECT_TRUE(fs::is_empty(parent_)) << "a file was written";
  }

  fs::path root_, parent_, capture_, dir_;
};

TEST_F(CliErrorsTest, UnknownFlag) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--frobnicate"}, "--frobnicate");
}

TEST_F(CliErrorsTest, MissingMesh) { expectUsageError({"analyze", "-o", dir_.string()}, "MESH"); }

TEST_F(CliErrorsTest, LevelOne) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--level", "1"}, "--level");
}

TEST_F(CliErrorsTest, LevelSeven) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--level", "7"}, "--level");
}

TEST_F(CliErrorsTest, LevelNine) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--level", "9"}, "--level");
}

TEST_F(CliErrorsTest, LevelThatIsNotANumber) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--level", "three"}, "--level");
}

TEST_F(CliErrorsTest, NegativeMu) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--mu", "-1"}, "--mu");
}

TEST_F(CliErrorsTest, NanMu) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--mu", "nan"}, "--mu");
}

TEST_F(CliErrorsTest, NegativeTop) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--top", "-5"}, "--top");
}

TEST_F(CliErrorsTest, UnknownRhoSource) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--rho", "bogus"},
                   "--rho: must be one of wavefronts, surface; got 'bogus'");
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--contact-normals", "tr"},
                   "--contact-normals");
}

TEST_F(CliErrorsTest, RhoAngleAndCapOutOfRange) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--rho-angle", "95"}, "--rho-angle");
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--rho-angle", "0"}, "--rho-angle");
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--rho-max", "0"}, "--rho-max");
}

TEST_F(CliErrorsTest, EpsilonKernelPairsOutOfRange) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--epsilon-kernel-pairs", "-1"},
                   "--epsilon-kernel-pairs");
}

TEST_F(CliErrorsTest, ZeroMaxTriangles) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--max-triangles", "0"},
                   "--max-triangles");
}

TEST_F(CliErrorsTest, MaxTrianglesBeyond32Bits) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--max-triangles", "99999999999"},
                   "--max-triangles");
}

TEST_F(CliErrorsTest, NoCommand) { expectUsageError({}, "subcommand"); }

TEST_F(CliErrorsTest, TwoMeshes) {
  expectUsageError({"analyze", kBox, kBox, "-o", dir_.string()}, "box_25mm.stl");
}

TEST_F(CliErrorsTest, UsageIsCheckedBeforeTheFile) {
  // A bad parameter wins over a missing file: nothing is read before validation.
  expectUsageError(
      {"analyze", (parent_ / "missing.obj").string(), "-o", dir_.string(), "--level", "9"},
      "--level");
}

TEST_F(CliErrorsTest, UsageErrorWithoutOutputFolderWritesNothingInTheWorkingDirectory) {
  // Without -o the folder would be dkgrasp-out/<stem> in the working directory (parent_).
  expectUsageError({"analyze", kBox, "--level", "1"}, "--level");
}

TEST_F(CliErrorsTest, HelpOnAnalyze) {
  const Outcome r = run({"analyze", "--help"});
  ASSERT_TRUE(r.exited()) << r.err;
  EXPECT_EQ(r.code(), 0) << r.err;
  EXPECT_NE(r.out.find("MESH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--level"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--max-triangles"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::is_empty(parent_));
}

TEST_F(CliErrorsTest, Version) {
  const Outcome r = run({"--version"});
  ASSERT_TRUE(r.exited()) << r.err;
  EXPECT_EQ(r.code(), 0) << r.err;
  EXPECT_EQ(r.out.rfind("dkgrasp ", 0), 0u) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::is_empty(parent_));
}

TEST_F(CliErrorsTest, OutputFolderThatIsAFileIsAnOutputError) {
  std::ofstream(parent_ / "taken") << "a file, not a folder\n";
  const Outcome r = run({"analyze", kBox, "-o", (parent_ / "taken").string(), "--level", "2"});
  ASSERT_TRUE(r.exited()) << r.err;
  EXPECT_EQ(r.code(), kExitOutput) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("taken"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_regular_file(parent_ / "taken"));
}

}  // namespace
}  // namespace dk

namespace dk {
namespace {

TEST_F(CliErrorsTest, UnknownGripper) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--gripper", "franka"},
                   "--gripper must be none, a built-in (panda, robotiq-2f85, generic) or a "
                   "gripper JSON file; got 'franka'");
  expectUsageError({"score", kBox, "-o", dir_.string(), "--poses", "p.csv", "--gripper", "x"},
                   "--gripper");
}

TEST_F(CliErrorsTest, UnknownUnits) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--units", "furlong"},
                   "--units: must be one of auto, m, cm, mm, in; got 'furlong'");
}

TEST_F(CliErrorsTest, GripperFlagsThatCannotWork) {
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--export-poses", "p.csv"},
                   "--export-poses needs a gripper");
  expectUsageError(
      {"analyze", kBox, "-o", dir_.string(), "--gripper", "panda", "--finger-width", "1"},
      "--gripper cannot be combined");
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--approach-from", "0,1"},
                   "--approach-from");
  expectUsageError({"analyze", kBox, "-o", dir_.string(), "--approach-cone", "0"},
                   "--approach-cone");
  expectUsageError({"score", kBox, "-o", dir_.string()}, "exactly one of --pairs FILE and --poses");
  expectUsageError({"score", kBox, "-o", dir_.string(), "--poses", "p.csv"},
                   "score --poses needs a gripper");
  expectUsageError({"score", kBox, "-o", dir_.string(), "--poses", "p.csv", "--gripper", "panda",
                    "--pose-convention", "graspit"},
                   "--pose-convention");
}

TEST_F(CliErrorsTest, ABadGripperFileIsBadInputNamingTheFile) {
  const fs::path file = root_ / "gripper.json";
  std::ofstream(file) << R"({"schema": "dkgrasp.gripper/1", "opening": {"max": -1}})";
  const Outcome r = run({"analyze", kBox, "-o", dir_.string(), "--gripper", file.string()});
  EXPECT_EQ(r.code(), kExitBadInput) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find(file.string() + ": pad is missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_));
}

}  // namespace
}  // namespace dk
