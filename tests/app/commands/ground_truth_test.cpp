// `dkgrasp ground-truth` on the real binary: a JSON file that `eval` reads back, the same bytes on
// a second run, and nothing written for a bad mesh.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "app/files/contact_pairs_file.h"
#include "core/util/errors.h"
#include "tests/app/support/run_binary.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class GroundTruthCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dkgrasp_gt_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "capture");
  }
  void TearDown() override { fs::remove_all(dir_); }

  int run(const std::vector<std::string>& args) {
    std::vector<std::string> command = {DKGRASP_BINARY, "ground-truth"};
    command.insert(command.end(), args.begin(), args.end());
    const int status = test::runUnderTimeout(command, "", (dir_ / "capture").string(), out_, err_);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(GroundTruthCommand, BoxGivesSeparatedAntipodalPairsReproducibly) {
  const std::string box = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";
  const fs::path file_path = dir_ / "gt" / "box.json";
  ASSERT_EQ(run({box, "-o", file_path.string(), "--samples", "300", "--pairs", "4"}), 0) << err_;
  EXPECT_EQ(out_, file_path.string() + "\n");
  const std::vector<ContactPair> pairs = readContactPairs(file_path.string());
  const nlohmann::json file = nlohmann::json::parse(readText(file_path));
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(file["ground_truth"]["samples"], 300);
  EXPECT_EQ(file["ground_truth"]["mesh"], "box_25mm.stl");
  for (size_t k = 0; k < pairs.size(); ++k) {
    const double eps = file["pairs"][k]["epsilon"].get<double>();
    EXPECT_GT(eps, 0.0);
    if (k > 0) {
      EXPECT_LE(eps, file["pairs"][k - 1]["epsilon"].get<double>());
    }
    // Input coordinates: on the box's faces, which span (1.75, 4.84, 0) to (26.75, 29.84, 25).
    const Eigen::Vector3d lo(1.7525228, 4.8363113, 0.0), hi(26.7525234, 29.8363113, 25.0);
    for (const Eigen::Vector3d& p : {pairs[k].p, pairs[k].q}) {
      const double to_face = std::min((p - lo).minCoeff(), (hi - p).minCoeff());
      EXPECT_NEAR(to_face, 0.0, 1e-4);
    }
  }
  const std::string first = readText(file_path);
  ASSERT_EQ(run({box, "-o", file_path.string(), "--samples", "300", "--pairs", "4"}), 0) << err_;
  EXPECT_EQ(readText(file_path), first);
}

TEST_F(GroundTruthCommand, BadMeshWritesNothing) {
  const fs::path junk = dir_ / "junk.obj";
  std::ofstream(junk) << "not a mesh\n";
  const fs::path file_path = dir_ / "gt" / "junk.json";
  EXPECT_EQ(run({junk.string(), "-o", file_path.string()}), kExitBadInput);
  EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "gt"));
  EXPECT_EQ(run({junk.string(), "-o", file_path.string(), "--samples", "1"}), kExitUsage);
}

}  // namespace
}  // namespace dk
