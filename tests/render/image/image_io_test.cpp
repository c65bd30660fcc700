#include "render/image/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace dk::render {
namespace {

namespace fs = std::filesystem;

cv::Mat gradient() {
  cv::Mat image(64, 96, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<unsigned char>(x * 2), static_cast<unsigned char>(y * 3), 128);
    }
  }
  return image;
}

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::path(::testing::TempDir()) /
                 ("dkgrasp_image_io_" + std::to_string(::getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) {
      names.push_back(entry.path().filename().string());
    }
    return names;
  }
  fs::path directory_;
};

TEST_F(ImageIoTest, EncodedPngDecodesToTheSamePixels) {
  const cv::Mat image = gradient();
  for (PngMode mode : {PngMode::kFast, PngMode::kCompact}) {
    const std::vector<unsigned char> bytes = encodePng(image, mode);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes[1], 'P');
    const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(cv::norm(decoded, image, cv::NORM_INF), 0.0) << static_cast<int>(mode);
  }
  EXPECT_THROW(encodePng(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(encodePng(cv::Mat(4, 4, CV_32FC1)), std::invalid_argument);
  cv::Mat gray;
  cv::extractChannel(image, gray, 0);
  EXPECT_EQ(cv::norm(cv::imdecode(encodePng(gray), cv::IMREAD_UNCHANGED), gray, cv::NORM_INF), 0.0);
}

TEST_F(ImageIoTest, WritePngLeavesOnlyTheFinishedFile) {
  const cv::Mat image = gradient();
  const std::string path = (directory_ / "figure.png").string();
  writePng(path, image);
  EXPECT_EQ(entries(), std::vector<std::string>{"figure.png"});
  EXPECT_EQ(cv::norm(cv::imread(path, cv::IMREAD_UNCHANGED), image, cv::NORM_INF), 0.0);
  // Overwriting replaces the file in one step and still leaves nothing else.
  writePng(path, 255 - image);
  EXPECT_EQ(entries(), std::vector<std::string>{"figure.png"});
  EXPECT_EQ(cv::norm(cv::imread(path, cv::IMREAD_UNCHANGED), 255 - image, cv::NORM_INF), 0.0);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST_F(ImageIoTest, FailuresThrowAndLeaveNoTemporaryFile) {
  EXPECT_THROW(writePng((directory_ / "missing" / "figure.png").string(), gradient()),
               std::runtime_error);
  // Renaming onto a directory fails after the temporary file was written.
  fs::create_directories(directory_ / "taken.png");
  EXPECT_THROW(writePng((directory_ / "taken.png").string(), gradient()), std::runtime_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"taken.png"});
  EXPECT_THROW(writePng((directory_ / "empty.png").string(), cv::Mat()), std::runtime_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"taken.png"});
}

}  // namespace
}  // namespace dk::render
