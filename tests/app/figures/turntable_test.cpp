// The turntable: layers, options, the two files decoded back (OpenCV's VideoCapture for the
// MP4, libwebp's WebPAnimDecoder for the WebP), facts about the frames (the object centred and
// whole, turning, lit from the eye, a caption bar), reproducibility, and the command's errors.
#include "app/figures/turntable.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "app/commands/exit_codes.h"
#include "app/figures/turntable_layers.h"
#include "app/jobs/terminal_progress.h"
#include "app/pipeline/analysis.h"
#include "core/util/errors.h"
#include "render/image/video_encoding.h"
#include "tests/app/support/run_binary.h"
#include "tests/app/support/sphere_obj.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

// Small and quick: 16 frames (22.5° apart) of 192^2.
constexpr int kFrames = 16;
constexpr int kSize = 192;

std::string data(const std::string& name) { return std::string(DKGRASP_TEST_DATA) + "/" + name; }

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dkgrasp_turntable_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

std::vector<unsigned char> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An L-shaped block: no symmetry that would make two views of the orbit alike.
const Analysis& cornerAnalysis() {
  static const Analysis a = [] {
    AnalysisOptions o;
    o.mesh_path = data("l_corner.off");
    o.model.level = 2;
    return analyze(o);
  }();
  return a;
}

FigureRenderer& figureRenderer() {
  static FigureRenderer renderer;
  return renderer;
}

TurntableOptions smallOptions() {
  TurntableOptions o;
  o.frames = kFrames;
  o.size = kSize;
  o.quiet = true;
  return o;
}

// The turntable of the corner with the default layers, written once for the tests that read it.
const fs::path& cornerTurntable() {
  static const fs::path dir = [] {
    const fs::path d = freshDir("corner");
    writeTurntable(cornerAnalysis(), smallOptions(), figureRenderer(), d);
    return d;
  }();
  return dir;
}

double meanAbsDifference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar m = cv::mean(diff);
  return (m[0] + m[1] + m[2]) / 3;
}

bool isBackground(const cv::Vec3b& p) { return p[0] >= 240 && p[1] >= 240 && p[2] >= 240; }

// The rows above the caption bar: where the pale bar (246 grey with a darker top line) starts.
int viewHeight(const cv::Mat& frame) {
  for (int y = frame.rows - 1; y > 0; --y) {
    const cv::Vec3b p = frame.at<cv::Vec3b>(y, 1);
    if (p[0] < 225) return y;  // the bar's top border line
  }
  return frame.rows;
}

// ---- Layers and options.

TEST(TurntableLayers, DefaultIsKernelsAndGrasp) {
  const std::vector<TurntableLayer> layers = parseTurntableLayers({});
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].kind, TurntableLayerKind::kKernels);
  EXPECT_EQ(layers[1].kind, TurntableLayerKind::kGrasp);
}

TEST(TurntableLayers, ParsesListsOrdersAndRepeats) {
  const std::vector<TurntableLayer> layers = parseTurntableLayers({"cc:5, safety", "grasp,safety"});
  ASSERT_EQ(layers.size(), 3u);
  EXPECT_EQ(layers[0].kind, TurntableLayerKind::kConeCurvature);
  EXPECT_EQ(layers[0].order, 5);
  EXPECT_EQ(layers[0].name, "cc:5");
  EXPECT_EQ(layers[1].kind, TurntableLayerKind::kSafety);
  EXPECT_EQ(layers[2].kind, TurntableLayerKind::kGrasp);
  EXPECT_EQ(parseTurntableLayers({"fit"})[0].kind, TurntableLayerKind::kFit);
}

TEST(TurntableLayers, RefusesUnknownNamesBadOrdersAndTwoSurfaces) {
  for (const char* bad : {"kernel", "cc:0", "cc:21", "cc:", "cc:x", "cc:2.5", "", "grasp,"})
    EXPECT_THROW(parseTurntableLayers({std::string(bad)}), OptionError) << bad;
  EXPECT_THROW(parseTurntableLayers({"kernels,cc:2"}), OptionError);
  EXPECT_THROW(parseTurntableLayers({"fit", "kernels"}), OptionError);
}

TEST(TurntableOptions, ValidateRefusesOddAndAbsurdValues) {
  EXPECT_NO_THROW(validate(TurntableOptions{}));
  auto with = [](auto change) {
    TurntableOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.size = 721; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.size = 64; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.size = 100000; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.frames = 0; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.frames = 1000000; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.fps = 0; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.elevation_degrees = 90; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.up_axis = "w"; })), OptionError);
  EXPECT_THROW(validate(with([](TurntableOptions& o) { o.layers = {"nope"}; })), OptionError);
}

TEST(TerminalProgress, TextsSayDoneRateAndTimeLeft) {
  EXPECT_EQ(progressText("turntable", 0, 72, "frames", 0.0), "turntable: 0/72 frames");
  EXPECT_EQ(progressText("turntable", 36, 72, "frames", 2.0),
            "turntable: 36/72 frames, 18.0 frames/s, 2.0 s left");
  EXPECT_EQ(progressText("turntable", 72, 72, "frames", 4.0),
            "turntable: 72/72 frames, 18.0 frames/s, done in 4.0 s");
}

TEST(TerminalProgress, SilentWhenDisabledOneLineWhenEnabled) {
  std::ostringstream quiet, shown;
  {
    ProgressLine off(quiet, false, "t", 3);
    for (int i = 1; i <= 3; ++i) off.update(i);
  }
  EXPECT_EQ(quiet.str(), "");
  {
    ProgressLine on(shown, true, "t", 3);
    for (int i = 1; i <= 3; ++i) on.update(i);
  }
  const std::string text = shown.str();
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("3/3"), std::string::npos);
}

// ---- The files.

TEST(Turntable, WritesBothFilesAndNoTemporaries) {
  const fs::path& dir = cornerTurntable();
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"turntable.mp4", "turntable.webp"}));
}

TEST(Turntable, Mp4IsH264WithEveryFrame) {
  const fs::path mp4 = cornerTurntable() / "turntable.mp4";
  cv::VideoCapture capture(mp4.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  const int fourcc = static_cast<int>(capture.get(cv::CAP_PROP_FOURCC));
  EXPECT_EQ(fourcc, cv::VideoWriter::fourcc('a', 'v', 'c', '1'));
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 24.0, 0.01);
  int frames = 0;
  for (cv::Mat frame; capture.read(frame); ++frames) {
    EXPECT_EQ(frame.cols, kSize);
    EXPECT_EQ(frame.rows, kSize);
  }
  EXPECT_EQ(frames, kFrames);
}

TEST(Turntable, WebpHasEveryFrameAndTheCameraTurns) {
  const render::DecodedAnimation webp =
      render::decodeAnimatedWebp(readBytes(cornerTurntable() / "turntable.webp"));
  EXPECT_EQ(webp.width, kSize);
  EXPECT_EQ(webp.height, kSize);
  EXPECT_EQ(webp.loop_count, 0);
  ASSERT_EQ(static_cast<int>(webp.frames.size()), kFrames);
  EXPECT_NEAR(webp.timestamps_ms.back(), 1000.0 * kFrames / 24.0, 1.0);
  // Every step of the orbit changes the picture; the last frame is one step before the first,
  // so the loop closes: first and last are about as close as two neighbours, and much closer
  // than the view from the other side.
  std::vector<double> steps;
  for (int i = 0; i + 1 < kFrames; ++i) {
    steps.push_back(meanAbsDifference(webp.frames[i], webp.frames[i + 1]));
    EXPECT_GT(steps.back(), 0.5) << "frames " << i << " and " << i + 1 << " are alike";
  }
  const double closing = meanAbsDifference(webp.frames.back(), webp.frames.front());
  const double opposite = meanAbsDifference(webp.frames.front(), webp.frames[kFrames / 2]);
  EXPECT_LT(closing, 1.5 * *std::max_element(steps.begin(), steps.end()));
  EXPECT_LT(closing, 0.6 * opposite);
}

TEST(Turntable, ObjectStaysCentredAndWholeUnderACaptionBar) {
  const render::DecodedAnimation webp =
      render::decodeAnimatedWebp(readBytes(cornerTurntable() / "turntable.webp"));
  for (int i = 0; i < kFrames; ++i) {
    const cv::Mat& frame = webp.frames[i];
    const int view = viewHeight(frame);
    EXPECT_GT(view, frame.rows * 3 / 4) << i;
    EXPECT_LT(view, frame.rows - 16) << i;
    // Nothing touches the view's border (the orbit is fitted, nothing clipped) ...
    long border = 0;
    for (int x = 0; x < frame.cols; ++x)
      border += !isBackground(frame.at<cv::Vec3b>(0, x)) +
                !isBackground(frame.at<cv::Vec3b>(view - 2, x));
    for (int y = 0; y < view - 1; ++y)
      border += !isBackground(frame.at<cv::Vec3b>(y, 0)) +
                !isBackground(frame.at<cv::Vec3b>(y, frame.cols - 1));
    EXPECT_EQ(border, 0) << "frame " << i;
    // ... the object covers a fair part of it, around the middle ...
    double sx = 0, sy = 0, count = 0;
    for (int y = 0; y < view - 1; ++y)
      for (int x = 0; x < frame.cols; ++x)
        if (!isBackground(frame.at<cv::Vec3b>(y, x))) {
          sx += x;
          sy += y;
          ++count;
        }
    EXPECT_GT(count, 0.08 * frame.cols * view) << i;
    EXPECT_NEAR(sx / count, 0.5 * frame.cols, 0.15 * frame.cols) << i;
    EXPECT_NEAR(sy / count, 0.5 * view, 0.15 * view) << i;
    // ... and the caption bar holds dark text.
    long dark = 0;
    for (int y = view + 1; y < frame.rows; ++y)
      for (int x = 0; x < frame.cols / 2; ++x) {
        const cv::Vec3b p = frame.at<cv::Vec3b>(y, x);
        dark += p[0] < 100 && p[1] < 100 && p[2] < 100;
      }
    EXPECT_GT(dark, 50) << i;
  }
}

TEST(Turntable, BothFilesAreReproducible) {
  const fs::path dir = freshDir("again");
  writeTurntable(cornerAnalysis(), smallOptions(), figureRenderer(), dir);
  EXPECT_EQ(readBytes(dir / "turntable.webp"), readBytes(cornerTurntable() / "turntable.webp"));
  // libx264 is deterministic for a given thread count unless told otherwise.
  EXPECT_EQ(readBytes(dir / "turntable.mp4"), readBytes(cornerTurntable() / "turntable.mp4"));
}

TEST(Turntable, TheLightRidesWithTheCamera) {
  // A sphere in one colour under lights that ride with the camera looks the same from
  // everywhere: its brightest spot sits at the same place on its disc in every frame (near the
  // middle: the headlight; a little towards the view-fixed fill light). A light fixed in the
  // world would move across it as the camera turns.
  const fs::path mesh = test::writeUvSphereObj("dkgrasp_turntable_test_sphere", 32, 64);
  AnalysisOptions ao;
  ao.mesh_path = mesh.string();
  ao.model.level = 2;
  const Analysis sphere = analyze(ao);
  TurntableOptions o = smallOptions();
  o.frames = 8;
  o.layers = {"fit"};  // the fit of a sphere is near perfect: one colour all over
  const fs::path dir = freshDir("sphere");
  writeTurntable(sphere, o, figureRenderer(), dir);
  // libwebp merges identical consecutive frames into one shown longer; when all are alike, as
  // here, the file is one still image.
  EXPECT_GE(render::decodeAnimatedWebp(readBytes(dir / "turntable.webp")).frames.size(), 1u);
  std::vector<cv::Mat> frames;
  cv::VideoCapture capture((dir / "turntable.mp4").string(), cv::CAP_FFMPEG);
  for (cv::Mat frame; capture.read(frame);) frames.push_back(frame.clone());
  ASSERT_EQ(static_cast<int>(frames.size()), o.frames);
  std::vector<cv::Point2d> offsets;  // of the brightest spot from the disc's centre, in radii
  for (int i = 0; i < o.frames; ++i) {
    cv::Mat gray;
    const cv::Mat view = frames[i].rowRange(0, viewHeight(frames[i]) - 1);
    cv::cvtColor(view, gray, cv::COLOR_BGR2GRAY);
    const cv::Mat object = gray < 240;
    const cv::Moments disc = cv::moments(object, true);
    // Away from the outline, whose pixels blend with the white background.
    cv::Mat inside;
    cv::erode(object, inside, cv::Mat(), cv::Point(-1, -1), 4);
    double peak = 0;
    cv::minMaxLoc(gray, nullptr, &peak, nullptr, nullptr, inside);
    const cv::Moments bright = cv::moments(inside & (gray >= peak - 4), true);
    ASSERT_GT(disc.m00, 0);
    ASSERT_GT(bright.m00, 0);
    const double radius = std::sqrt(disc.m00 / 3.14159265358979323846);
    offsets.emplace_back((bright.m10 / bright.m00 - disc.m10 / disc.m00) / radius,
                         (bright.m01 / bright.m00 - disc.m01 / disc.m00) / radius);
    EXPECT_LT(std::hypot(offsets.back().x, offsets.back().y), 0.35) << i;
    EXPECT_LT(std::hypot(offsets.back().x - offsets[0].x, offsets.back().y - offsets[0].y), 0.06)
        << i;
  }
}

TEST(Turntable, LayersChangeThePicture) {
  TurntableOptions o = smallOptions();
  o.frames = 4;
  o.layers = {"cc:2"};
  const fs::path dir = freshDir("cc2");
  writeTurntable(cornerAnalysis(), o, figureRenderer(), dir);
  const render::DecodedAnimation cc = render::decodeAnimatedWebp(readBytes(dir / "turntable.webp"));
  const render::DecodedAnimation kernels =
      render::decodeAnimatedWebp(readBytes(cornerTurntable() / "turntable.webp"));
  EXPECT_GT(meanAbsDifference(cc.frames.front(), kernels.frames.front()), 2.0);
}

TEST(Turntable, AnOrderTheAnalysisLacksWritesNothing) {
  TurntableOptions o = smallOptions();
  o.layers = {"cc:15"};  // the analysis computes orders 1..10
  const fs::path dir = freshDir("cc15");
  EXPECT_THROW(writeTurntable(cornerAnalysis(), o, figureRenderer(), dir), OptionError);
  EXPECT_FALSE(fs::exists(dir));
}

// ---- The command.

struct CommandRun {
  int code = -1;
  std::string out, err;
};

CommandRun dkgrasp(const std::vector<std::string>& args, const fs::path& root) {
  fs::create_directories(root / "capture");
  std::vector<std::string> command{DKGRASP_BINARY};
  command.insert(command.end(), args.begin(), args.end());
  CommandRun r;
  const int status =
      test::runUnderTimeout(command, root.string(), (root / "capture").string(), r.out, r.err);
  r.code = status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(TurntableCommand, WritesTheFilesQuietlyWhenStderrIsNoTerminal) {
  const fs::path root = freshDir("command");
  const fs::path out = root / "out";
  const CommandRun r = dkgrasp({"turntable", data("box_25mm.stl"), "-o", out.string(), "--frames",
                                "6", "--size", "128", "--layers", "kernels", "--level", "2"},
                               root);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, (out / "turntable.mp4").string() + "\n");
  EXPECT_EQ(r.err, "");  // no progress line into a file
  EXPECT_EQ(render::probeVideo(out / "turntable.mp4").frames, 6);
  EXPECT_EQ(render::decodeAnimatedWebp(readBytes(out / "turntable.webp")).frames.size(), 6u);
}

TEST(TurntableCommand, TimingsPrintTheSplit) {
  const fs::path root = freshDir("command_timings");
  const CommandRun r = dkgrasp({"turntable", data("box_25mm.stl"), "-o", (root / "out").string(),
                                "--frames", "4", "--size", "128", "--level", "2", "--timings"},
                               root);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* part : {"render", "read-back", "H.264", "WebP"})
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

TEST(TurntableCommand, BadInputAndUsageExitWithTheirCodesAndWriteNothing) {
  const fs::path root = freshDir("command_errors");
  const fs::path out = root / "out";
  struct Case {
    std::vector<std::string> args;
    int code;
  };
  const std::string box = data("box_25mm.stl");
  const std::vector<Case> cases = {
      {{"turntable", (root / "missing.obj").string(), "-o", out.string()}, kExitBadInput},
      {{"turntable", box, "-o", out.string(), "--size", "161"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--size", "99999"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--size", "-4"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--frames", "0"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--frames", "1000000"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--layers", "kernels,fit"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--layers", "sparkles"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--fps", "0"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--elevation", "90"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--webp-quality", "0"}, kExitUsage},
      {{"turntable", box, "-o", out.string(), "--up", "w"}, kExitUsage},
  };
  for (const Case& c : cases) {
    const CommandRun r = dkgrasp(c.args, root);
    EXPECT_EQ(r.code, c.code) << c.args[3] << " " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // A usage error names the flag typed, not the option's field.
    if (c.code == kExitUsage) EXPECT_NE(r.err.find(c.args[4]), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out)) << "written for " << r.err;
  }
}

TEST(TurntableCommand, WithoutAnH264EncoderExitsFiveAndLeavesNothing) {
  // OpenCV's own switch that disables its FFmpeg backend: VideoWriter then cannot make avc1.
  const fs::path root = freshDir("command_no_ffmpeg");
  const fs::path out = root / "out";
  ::setenv("OPENCV_VIDEOIO_PRIORITY_FFMPEG", "0", 1);
  const CommandRun r = dkgrasp({"turntable", data("box_25mm.stl"), "-o", out.string(), "--frames",
                                "4", "--size", "128", "--level", "2"},
                               root);
  ::unsetenv("OPENCV_VIDEOIO_PRIORITY_FFMPEG");
  EXPECT_EQ(r.code, kExitOutput) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find((out / "turntable.mp4").string() + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("H.264"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out)) << "the folder made for the run stays behind";
}

TEST(TurntableCommand, AnUnwritableFolderExitsFiveAndLeavesNothing) {
  const fs::path root = freshDir("command_unwritable");
  fs::create_directories(root);
  std::ofstream(root / "file.txt") << "not a folder";
  const CommandRun r =
      dkgrasp({"turntable", data("box_25mm.stl"), "-o", (root / "file.txt" / "out").string(),
               "--frames", "4", "--size", "128", "--level", "2"},
              root);
  EXPECT_EQ(r.code, kExitOutput) << r.err;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(root)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"capture", "file.txt"}));
}

}  // namespace
}  // namespace dk
