// One figure built the way the application builds its figures: rendered views of a mesh with a
// per-vertex scalar, glyphs, labels placed with Camera::project, a colour bar, title bars, a
// sheet and a table. Checks facts about the result and saves it for a person to look at.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "render/gl/renderer.h"
#include "render/image/color_bar.h"
#include "render/image/figure_layout.h"
#include "render/image/text.h"
#include "render/scene/camera.h"
#include "render/scene/colormaps.h"
#include "render/scene/glyph_geometry.h"
#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

TEST(FigureShowcase, ViewsWithScalarsGlyphsLabelsBarAndTable) {
  Scene scene;
  Mesh body = unitSphereMesh(4);
  body.vertices.col(0) *= 1.4;  // an ellipsoid, so views differ
  body.vertex_normals.resize(0, 3);
  const Eigen::VectorXd field = body.vertices.col(2) + 0.3 * body.vertices.col(0);
  const ScalarRange range = symmetricRangeOf(field);
  body.vertex_colors = mapScalars(Colormap::kDiverging, field, range);
  scene.meshes.push_back(body);
  ParallelGripper gripper;
  gripper.p = Eigen::Vector3d(-1.4, 0, 0);
  gripper.q = Eigen::Vector3d(1.4, 0, 0);
  gripper.approach = -Eigen::Vector3d::UnitZ();
  gripper.finger_width = 0.25;
  gripper.finger_depth = 1.6;
  scene.grippers.push_back(gripper);
  scene.points.push_back({gripper.p, 10.0, Rgb(0, 0, 0)});
  scene.points.push_back({gripper.q, 10.0, Rgb(0, 0, 0)});
  scene.arrows.push_back(
      {Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::UnitZ(), 0.8, Rgb(0.1f, 0.6f, 0.2f)});

  Renderer renderer(testing::sharedContext(Backend::kEgl));
  TextRenderer text;
  std::vector<cv::Mat> panels;
  const int size = 360;
  for (const char* view : {"front", "right", "top", "iso"}) {
    const Camera camera = Camera::framing(scene).setView(view);
    cv::Mat image = renderer.render(scene, camera, size, size);
    TextStyle label;
    label.size_px = 18;
    label.face = FontFace::kBold;
    for (const auto& [point, name] : {std::pair{gripper.p, "p"}, std::pair{gripper.q, "q"}}) {
      const ScreenPoint s = camera.project(point, size, size);
      text.draw(image, name, cv::Point2d(s.pixel.x() + 8, s.pixel.y() - 8), label);
    }
    ColorBarOptions bar;
    bar.colormap = Colormap::kDiverging;
    bar.range = range;
    bar.label = "σ (a.u.)";
    drawColorBar(image, cv::Rect(size - 70, 10, 64, size - 20), bar, text);
    panels.push_back(addTitleBar(image, std::string("view: ") + view, text));
  }
  SheetOptions sheet;
  sheet.columns = 2;
  sheet.title = "Showcase sheet";
  sheet.header_lines = {
      "scalar: z + 0.3 x on an ellipsoid, symmetric range ±" + formatTick(range.max, 0.01),
      "glyphs: parallel gripper, contact points, arrow"};
  const cv::Mat figure = composeSheet(panels, text, sheet);
  testing::saveForInspection("showcase_sheet", figure);

  Table table;
  table.header = {"#", "view", "τ", "score"};
  table.rows = {{"1", "front", "0.12", "0.93"}, {"2", "iso", "0.40", "0.71"}};
  table.align = {HAlign::kRight, HAlign::kLeft, HAlign::kRight, HAlign::kRight};
  const cv::Mat table_image = renderTable(table, text);
  testing::saveForInspection("showcase_table", table_image);

  EXPECT_EQ(figure.cols, 2 * sheet.margin_px + 2 * size + sheet.gap_px);
  // Both ends of the diverging map appear on the body: blue and red pixels.
  int blue = 0;
  int red = 0;
  for (int y = 0; y < figure.rows; ++y) {
    for (int x = 0; x < figure.cols; ++x) {
      const cv::Vec3b& p = figure.at<cv::Vec3b>(y, x);
      if (p[0] > p[2] + 60 && p[0] > p[1] + 30) ++blue;
      if (p[2] > p[0] + 60 && p[2] > p[1] + 60) ++red;
    }
  }
  EXPECT_GT(blue, 2000);
  EXPECT_GT(red, 2000);
  EXPECT_GT(table_image.cols, 100);
}

}  // namespace
}  // namespace dk::render
