#include "render/scene/colormaps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace dk::render {
namespace {

void expectRgb(const Rgb& actual, const Rgb& expected, float tolerance, const char* what) {
  EXPECT_NEAR(actual[0], expected[0], tolerance) << what;
  EXPECT_NEAR(actual[1], expected[1], tolerance) << what;
  EXPECT_NEAR(actual[2], expected[2], tolerance) << what;
}

TEST(Colormaps, DivergingIsWhiteAtZeroBlueBelowRedAbove) {
  EXPECT_EQ(diverging(0.0), Rgb(1.0f, 1.0f, 1.0f));
  for (double s : {-1.0, -0.5, -0.1}) {
    const Rgb c = diverging(s);
    EXPECT_GT(c[2], c[0] + 0.05f) << s;
    const Rgb mirrored = diverging(-s);
    EXPECT_GT(mirrored[0], mirrored[2] + 0.05f) << -s;
  }
  // Moreland's end points.
  expectRgb(diverging(-1.0), Rgb(59, 76, 192) / 255.0f, 0.01f, "cool end");
  expectRgb(diverging(1.0), Rgb(180, 4, 38) / 255.0f, 0.01f, "warm end");
  // Lightness falls monotonically away from zero on both sides.
  auto lightness = [](const Rgb& c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; };
  for (int i = 0; i < 20; ++i) {
    const double a = i / 20.0;
    const double b = (i + 1) / 20.0;
    EXPECT_GT(lightness(diverging(a)), lightness(diverging(b))) << a;
    EXPECT_GT(lightness(diverging(-a)), lightness(diverging(-b))) << -a;
  }
  expectRgb(diverging(-7.0), diverging(-1.0), 0.0f, "clamped");
}

TEST(Colormaps, ViridisEndpointsAndMonotoneLightness) {
  expectRgb(viridis(0.0), Rgb(0.267004f, 0.004874f, 0.329415f), 1e-6f, "t=0");
  expectRgb(viridis(1.0), Rgb(0.993248f, 0.906157f, 0.143936f), 1e-6f, "t=1");
  expectRgb(viridis(0.5), Rgb(0.128f, 0.567f, 0.551f), 0.01f, "t=0.5");
  float previous = -1.0f;
  for (int i = 0; i <= 50; ++i) {
    const Rgb c = viridis(i / 50.0);
    const float lightness = 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
    EXPECT_GT(lightness, previous) << i;
    previous = lightness;
  }
  expectRgb(viridis(-3.0), viridis(0.0), 0.0f, "clamped low");
  expectRgb(viridis(NAN), noneColor(), 0.0f, "NaN");
}

TEST(Colormaps, CategoricalIsStableDistinctAndGreyForNone) {
  expectRgb(categoricalColor(-1), noneColor(), 0.0f, "none");
  expectRgb(categoricalColor(-42), noneColor(), 0.0f, "none");
  EXPECT_NEAR(noneColor()[0], noneColor()[1], 1e-6f);
  std::set<std::tuple<int, int, int>> seen;
  for (int id = 0; id < 63; ++id) {
    const Rgb c = categoricalColor(id);
    const auto key = std::make_tuple(static_cast<int>(std::lround(c[0] * 255)),
                                     static_cast<int>(std::lround(c[1] * 255)),
                                     static_cast<int>(std::lround(c[2] * 255)));
    EXPECT_TRUE(seen.insert(key).second) << "id " << id << " repeats an earlier colour";
    expectRgb(categoricalColor(id), c, 0.0f, "deterministic");
    EXPECT_GT((c - noneColor()).norm(), 0.05f) << "id " << id << " looks like none";
  }
}

TEST(Colormaps, ScalarsMapThroughRanges) {
  const Eigen::VectorXd values = (Eigen::VectorXd(4) << -2.0, 0.0, 1.0, NAN).finished();
  const ScalarRange symmetric = symmetricRangeOf(values);
  EXPECT_EQ(symmetric.min, -2.0);
  EXPECT_EQ(symmetric.max, 2.0);
  const Colors colors = mapScalars(Colormap::kDiverging, values, symmetric);
  ASSERT_EQ(colors.rows(), 4);
  expectRgb(colors.row(0).transpose(), diverging(-1.0), 1e-6f, "min");
  expectRgb(colors.row(1).transpose(), Rgb(1, 1, 1), 1e-6f, "zero");
  expectRgb(colors.row(2).transpose(), diverging(0.5), 1e-6f, "half");
  expectRgb(colors.row(3).transpose(), noneColor(), 0.0f, "NaN");
  const ScalarRange range = rangeOf(values);
  EXPECT_EQ(range.min, -2.0);
  EXPECT_EQ(range.max, 1.0);
  expectRgb(mapScalar(Colormap::kViridis, 1.0, range), viridis(1.0), 1e-6f, "viridis max");
  EXPECT_EQ(rangeOf(Eigen::VectorXd::Constant(3, 5.0)).max, 5.5);
  EXPECT_EQ(symmetricRangeOf(Eigen::VectorXd::Zero(3)).max, 1.0);
  const Colors ids = categoricalColors((Eigen::VectorXi(2) << -1, 3).finished());
  expectRgb(ids.row(0).transpose(), noneColor(), 0.0f, "id -1");
  expectRgb(ids.row(1).transpose(), categoricalColor(3), 0.0f, "id 3");
}

}  // namespace
}  // namespace dk::render
