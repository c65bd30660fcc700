// What the mesh-loading tests share: the test data folder, and a fixture that writes small
// files at test time and checks the errors they get.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/io/mesh_loading.h"
#include "core/util/errors.h"

namespace dk::test {

inline std::string dataPath(const std::string& name) {
  return std::string(DKGRASP_TEST_DATA) + "/" + name;
}

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Small files written at test time (in a folder of the test's own), edge cases and every kind
/// of bad input.
class MeshLoadingFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("dkgrasp_loading_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::permissions(dir_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ignored);
    for (const auto& entry : std::filesystem::directory_iterator(dir_, ignored)) {
      std::filesystem::permissions(entry.path(), std::filesystem::perms::owner_all,
                                   std::filesystem::perm_options::add, ignored);
    }
    std::filesystem::remove_all(dir_, ignored);
  }

  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  // Binary STL of the test box with `count` written in its header and `facets` facets kept.
  std::string writeStl(const std::string& name, std::uint32_t count, int facets,
                       const std::string& header = "") const {
    std::string bytes = readBytes(dataPath("box_25mm.stl"));
    bytes.resize(84 + 50 * static_cast<std::size_t>(facets));
    if (!header.empty())
      std::memcpy(bytes.data(), header.data(), std::min<std::size_t>(80, header.size()));
    std::memcpy(bytes.data() + 80, &count, sizeof count);
    return write(name, bytes);
  }

  // Asserts that loading fails with InputError naming the file, in one line that starts in
  // lower case (or with an acronym such as "NaN" or "OFF"), mentioning `expected`.
  void expectInputError(const std::string& path, const std::string& expected,
                        const LoadOptions& options = {}) const {
    try {
      loadMesh(path, options);
      ADD_FAILURE() << path << ": loaded, expected an error containing \"" << expected << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(std::string(e.what()), path + ": " + e.problem());
      const std::string& problem = e.problem();
      ASSERT_FALSE(problem.empty());
      EXPECT_EQ(problem.find('\n'), std::string::npos) << problem;
      const std::string word = problem.substr(0, problem.find(' '));
      const auto upper = std::count_if(word.begin(), word.end(),
                                       [](unsigned char c) { return std::isupper(c) != 0; });
      EXPECT_TRUE(!std::isupper(static_cast<unsigned char>(problem[0])) || upper >= 2) << problem;
      EXPECT_NE(problem.find(expected), std::string::npos) << problem;
    }
  }

  std::filesystem::path dir_;
};

}  // namespace dk::test
