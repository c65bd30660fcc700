// H.264 and animated WebP: written, read back with OpenCV's VideoCapture and libwebp's
// WebPAnimDecoder (no ffmpeg program needed), checked for counts, sizes, codec and content.
#include "render/image/video_encoding.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace dk::render {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dkgrasp_video_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Frame i of a test clip: a red disc moving left to right over white, a blue bar at the top.
cv::Mat movingDisc(int i, int frames, int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int x = static_cast<int>(std::lround(0.2 * width + 0.6 * width * i / (frames - 1)));
  cv::circle(image, {x, height / 2}, height / 5, cv::Scalar(0, 0, 220), cv::FILLED, cv::LINE_AA);
  cv::rectangle(image, cv::Rect(0, 0, width, height / 8), cv::Scalar(200, 60, 0), cv::FILLED);
  return image;
}

// x of the centroid of the reddish pixels.
double redCentroidX(const cv::Mat& bgr) {
  double sum = 0, count = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      if (p[2] > 150 && p[1] < 100 && p[0] < 100) {
        sum += x;
        ++count;
      }
    }
  return count > 0 ? sum / count : -1;
}

double meanAbsDifference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar m = cv::mean(diff);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(H264Writer, WritesH264ThatDecodesToTheFrames) {
  const fs::path path = freshDir("h264") / "clip.mp4";
  constexpr int kFrames = 12, kWidth = 96, kHeight = 64;
  {
    H264Writer writer(path, kWidth, kHeight, 24.0);
    for (int i = 0; i < kFrames; ++i) writer.write(movingDisc(i, kFrames, kWidth, kHeight));
    EXPECT_EQ(writer.frames(), kFrames);
    writer.finish();
  }
  const VideoInfo info = probeVideo(path);
  EXPECT_EQ(info.fourcc, "avc1");
  EXPECT_EQ(info.frames, kFrames);
  EXPECT_EQ(info.width, kWidth);
  EXPECT_EQ(info.height, kHeight);
  EXPECT_NEAR(info.fps, 24.0, 0.01);

  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat frame; capture.read(frame);) frames.push_back(frame.clone());
  ASSERT_EQ(static_cast<int>(frames.size()), kFrames);
  double last_x = -1;
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_EQ(frames[i].cols, kWidth);
    EXPECT_EQ(frames[i].rows, kHeight);
    // Lossy, but close to what was written, and the disc moves right frame by frame.
    EXPECT_LT(meanAbsDifference(frames[i], movingDisc(i, kFrames, kWidth, kHeight)), 6.0) << i;
    const double x = redCentroidX(frames[i]);
    EXPECT_GT(x, last_x) << i;
    last_x = x;
  }
}

TEST(H264Writer, RefusesOddSizesWrongFramesAndOtherExtensions) {
  const fs::path dir = freshDir("h264_refuses");
  EXPECT_THROW(H264Writer(dir / "a.mp4", 65, 64, 24.0), std::invalid_argument);
  EXPECT_THROW(H264Writer(dir / "b.mp4", 64, 63, 24.0), std::invalid_argument);
  EXPECT_THROW(H264Writer(dir / "c.mp4", 64, 64, 0.0), std::invalid_argument);
  EXPECT_THROW(H264Writer(dir / "d.avi", 64, 64, 24.0), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir));  // refused before any file was made
  H264Writer writer(dir / "e.mp4", 64, 64, 24.0);
  EXPECT_THROW(writer.write(cv::Mat(64, 66, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(writer.write(cv::Mat(64, 64, CV_8UC4)), std::invalid_argument);
}

TEST(H264Writer, FinishFailsWithoutFrames) {
  const fs::path path = freshDir("h264_empty") / "empty.mp4";
  H264Writer writer(path, 64, 64, 24.0);
  EXPECT_THROW(writer.finish(), std::runtime_error);
}

TEST(AnimatedWebp, LosslessFramesDecodeExactlyWithTheirTimes) {
  constexpr int kFrames = 7, kWidth = 80, kHeight = 48;
  WebpOptions options;
  options.lossless = true;
  AnimatedWebpEncoder encoder(kWidth, kHeight, options);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < kFrames; ++i) {
    frames.push_back(movingDisc(i, kFrames, kWidth, kHeight));
    encoder.add(frames.back(), 40 + i);
  }
  const std::vector<unsigned char> bytes = encoder.finish();
  const DecodedAnimation decoded = decodeAnimatedWebp(bytes);
  EXPECT_EQ(decoded.width, kWidth);
  EXPECT_EQ(decoded.height, kHeight);
  EXPECT_EQ(decoded.loop_count, 0);
  ASSERT_EQ(static_cast<int>(decoded.frames.size()), kFrames);
  int end = 0;
  for (int i = 0; i < kFrames; ++i) {
    end += 40 + i;
    EXPECT_EQ(decoded.timestamps_ms[i], end) << i;
    EXPECT_EQ(cv::norm(decoded.frames[i], frames[i], cv::NORM_INF), 0.0) << i;
  }
}

TEST(AnimatedWebp, LossyFramesAreCloseAndTheBytesReproducible) {
  constexpr int kFrames = 6, kWidth = 64, kHeight = 64;
  auto encode = [&] {
    AnimatedWebpEncoder encoder(kWidth, kHeight);
    for (int i = 0; i < kFrames; ++i) encoder.add(movingDisc(i, kFrames, kWidth, kHeight), 42);
    return encoder.finish();
  };
  const std::vector<unsigned char> first = encode();
  EXPECT_EQ(first, encode());
  const DecodedAnimation decoded = decodeAnimatedWebp(first);
  ASSERT_EQ(static_cast<int>(decoded.frames.size()), kFrames);
  for (int i = 0; i < kFrames; ++i)
    EXPECT_LT(meanAbsDifference(decoded.frames[i], movingDisc(i, kFrames, kWidth, kHeight)), 6.0)
        << i;
  EXPECT_GT(meanAbsDifference(decoded.frames.front(), decoded.frames.back()), 10.0);
}

TEST(AnimatedWebp, RefusesBadFramesAndBadBytes) {
  EXPECT_THROW(AnimatedWebpEncoder(0, 10), std::invalid_argument);
  WebpOptions bad;
  bad.method = 7;
  EXPECT_THROW(AnimatedWebpEncoder(10, 10, bad), std::invalid_argument);
  AnimatedWebpEncoder encoder(32, 32);
  EXPECT_THROW(encoder.add(cv::Mat(32, 30, CV_8UC3), 40), std::invalid_argument);
  EXPECT_THROW(encoder.add(cv::Mat(32, 32, CV_8UC3, cv::Scalar::all(0)), 0), std::invalid_argument);
  EXPECT_THROW(encoder.finish(), std::runtime_error);  // no frames
  const std::vector<unsigned char> garbage = {'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'E', 'B'};
  EXPECT_THROW(decodeAnimatedWebp(garbage), std::runtime_error);
}

}  // namespace
}  // namespace dk::render
