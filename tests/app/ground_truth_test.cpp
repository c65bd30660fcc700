// `dkgrasp ground-truth` on the real binary: a CSV that `eval` reads back, the same bytes on a
// second run, and nothing written for a bad mesh.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/contact_pair_file.h"
#include "core/errors.h"

namespace dk::test {
// Defined in cli_errors_test.cpp (tests/app has no shared header).
int runUnderTimeout(const std::vector<std::string>& command, const std::string& cwd,
                    const std::string& capture_dir, std::string& out, std::string& err);
}  // namespace dk::test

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
  const fs::path csv = dir_ / "gt" / "box.csv";
  ASSERT_EQ(run({box, "-o", csv.string(), "--samples", "300", "--pairs", "4"}), 0) << err_;
  EXPECT_EQ(out_, csv.string() + "\n");
  const ContactPairFile file = readContactPairs(csv.string());
  ASSERT_EQ(file.pairs.size(), 4u);
  ASSERT_EQ(file.extra_columns, std::vector<std::string>{"epsilon"});
  for (size_t k = 0; k < file.pairs.size(); ++k) {
    const double eps = file.extra[k][0];
    EXPECT_GT(eps, 0.0);
    if (k > 0) {
      EXPECT_LE(eps, file.extra[k - 1][0]);
    }
    // Input coordinates: on the box's faces, which span (1.75, 4.84, 0) to (26.75, 29.84, 25).
    const Eigen::Vector3d lo(1.7525228, 4.8363113, 0.0), hi(26.7525234, 29.8363113, 25.0);
    for (const Eigen::Vector3d& p : {file.pairs[k].p_input, file.pairs[k].q_input}) {
      const double to_face = std::min((p - lo).minCoeff(), (hi - p).minCoeff());
      EXPECT_NEAR(to_face, 0.0, 1e-4);
    }
  }
  const std::string first = readText(csv);
  ASSERT_EQ(run({box, "-o", csv.string(), "--samples", "300", "--pairs", "4"}), 0) << err_;
  EXPECT_EQ(readText(csv), first);
}

TEST_F(GroundTruthCommand, BadMeshWritesNothing) {
  const fs::path junk = dir_ / "junk.obj";
  std::ofstream(junk) << "not a mesh\n";
  const fs::path csv = dir_ / "gt" / "junk.csv";
  EXPECT_EQ(run({junk.string(), "-o", csv.string()}), kExitBadInput);
  EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "gt"));
  EXPECT_EQ(run({junk.string(), "-o", csv.string(), "--samples", "1"}), kExitUsage);
}

}  // namespace
}  // namespace dk
