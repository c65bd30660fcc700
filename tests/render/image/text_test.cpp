#include "render/image/text.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>

#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

int inkPixels(const cv::Mat& image) {
  return cv::countNonZero(testing::foregroundMask(image, {255, 255, 255}, 40));
}

cv::Mat drawOne(TextRenderer& text, const std::string& s, const TextStyle& style,
                cv::Size size = {96, 64}) {
  cv::Mat image(size, CV_8UC3, cv::Scalar(255, 255, 255));
  text.draw(image, s, cv::Point2d(8, 0.7 * size.height), style);
  return image;
}

TEST(Text, GreekAndSymbolsProduceRealGlyphsWithInk) {
  TextRenderer text;
  TextStyle style;
  style.size_px = 32;
  // Each one alone, so a missing glyph cannot hide behind its neighbours' ink.
  for (const char* s : {"τ", "σ", "α", "λ", "χ", "ρ", "°", "±"}) {
    const std::u32string codepoints = decodeUtf8(s);
    ASSERT_EQ(codepoints.size(), 1u) << s;
    for (FontFace face : {FontFace::kRegular, FontFace::kBold, FontFace::kMono}) {
      style.face = face;
      EXPECT_TRUE(text.hasGlyph(codepoints[0], face)) << s;
      const int ink = inkPixels(drawOne(text, s, style));
      // "°" is the smallest glyph here and still covers a few dozen pixels at 32 px.
      EXPECT_GT(ink, 12) << s << " face " << static_cast<int>(face);
    }
  }
  EXPECT_FALSE(text.hasGlyph(0x10FFFD, FontFace::kRegular)) << "a private-use code point";
}

TEST(Text, SampleSheetForInspection) {
  TextRenderer text;
  cv::Mat image(220, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  TextStyle style;
  style.size_px = 28;
  text.draw(image, "Regular: τ σ α λ χ ρ 45° ±0.5", {12, 40}, style);
  style.face = FontFace::kBold;
  style.color = {0.7f, 0.1f, 0.1f};
  text.draw(image, "Bold: τ = 0.25, σ² ≈ 1.7", {12, 90}, style);
  style.face = FontFace::kMono;
  style.color = {0.1f, 0.2f, 0.7f};
  text.draw(image, "Mono: 0123456789 −1.5e-3", {12, 140}, style);
  style.face = FontFace::kRegular;
  style.size_px = 14;
  style.color = {0, 0, 0};
  text.draw(image, "small 14 px: the quick brown fox jumps over the lazy dog, λ=2", {12, 190},
            style);
  testing::saveForInspection("text_sample", image);
  EXPECT_GT(inkPixels(image), 3000);
}

TEST(Text, MeasureGrowsWithTextAndSize) {
  TextRenderer text;
  TextStyle style;
  style.size_px = 20;
  const TextExtent one = text.measure("x", style);
  const TextExtent three = text.measure("xxx", style);
  EXPECT_NEAR(three.width, 3 * one.width, 2);
  EXPECT_GT(one.ascent, 10);
  EXPECT_GT(one.descent, 2);
  EXPECT_EQ(one.lines, 1);
  style.size_px = 40;
  EXPECT_NEAR(text.measure("xxx", style).width, 2 * three.width, 3);
  const TextExtent two_lines = text.measure("ab\nlonger line", style);
  EXPECT_EQ(two_lines.lines, 2);
  EXPECT_EQ(two_lines.width, text.measure("longer line", style).width);
  EXPECT_EQ(two_lines.height(), two_lines.ascent + two_lines.line_advance + two_lines.descent);
}

TEST(Text, AlignmentPlacesInkAroundTheAnchor) {
  TextRenderer text;
  TextStyle style;
  style.size_px = 24;
  style.v_align = VAlign::kMiddle;
  for (HAlign align : {HAlign::kLeft, HAlign::kCenter, HAlign::kRight}) {
    style.h_align = align;
    cv::Mat image(60, 300, CV_8UC3, cv::Scalar(255, 255, 255));
    const cv::Rect box = text.draw(image, "Centred", {150, 30}, style);
    const cv::Point2d centroid = testing::maskCentroid(testing::foregroundMask(image));
    const double expected_x = align == HAlign::kLeft    ? 150 + 0.5 * box.width
                              : align == HAlign::kRight ? 150 - 0.5 * box.width
                                                        : 150;
    EXPECT_NEAR(centroid.x, expected_x, 6) << static_cast<int>(align);
    EXPECT_NEAR(centroid.y, 30, 5) << static_cast<int>(align);
  }
}

TEST(Text, UsesTheColourAndClipsAtBorders) {
  TextRenderer text;
  TextStyle style;
  style.size_px = 40;
  style.color = {1.0f, 0.0f, 0.0f};
  cv::Mat image(30, 30, CV_8UC3, cv::Scalar(255, 255, 255));
  text.draw(image, "WWWW", {-20, 35}, style);  // mostly outside
  double max_red = 0;
  bool saw_red = false;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (p[0] < 50 && p[1] < 50) saw_red = p[2] > 200 || saw_red;
      max_red = std::max<double>(max_red, p[2]);
    }
  }
  EXPECT_TRUE(saw_red);
  cv::Mat gray(4, 4, CV_8UC1);
  EXPECT_THROW(text.draw(gray, "x", {0, 0}, style), std::invalid_argument);
  style.size_px = 0;
  EXPECT_THROW(text.measure("x", style), std::invalid_argument);
}

TEST(Text, DecodesUtf8AndReplacesInvalidSequences) {
  EXPECT_EQ(decodeUtf8("aτ°"), std::u32string(U"aτ°"));
  EXPECT_EQ(decodeUtf8("\xF0\x9F\x98\x80"), std::u32string(U"\U0001F600"));
  EXPECT_EQ(decodeUtf8("a\xFFz"), std::u32string(U"a\uFFFDz"));
  EXPECT_EQ(decodeUtf8("\xC0\xAF"), std::u32string(U"\uFFFD")) << "overlong";
  EXPECT_EQ(decodeUtf8("\xE2\x82"), std::u32string(U"\uFFFD")) << "truncated";
  EXPECT_EQ(decodeUtf8("\xED\xA0\x80"), std::u32string(U"\uFFFD")) << "surrogate";
}

TEST(Text, MissingFontFileThrows) {
  FontFiles files;
  files.bold = "/nonexistent/font.ttf";
  EXPECT_THROW(TextRenderer{files}, std::runtime_error);
}

}  // namespace
}  // namespace dk::render
