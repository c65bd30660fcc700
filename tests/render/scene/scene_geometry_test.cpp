#include "render/scene/scene_geometry.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "render/scene/glyph_geometry.h"

namespace dk::render {
namespace {

Mesh twoTriangles() {
  Mesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  return mesh;
}

TEST(SceneGeometry, FaceColoursGoToEveryCornerAndFlatNormalsPerFace) {
  Scene scene;
  Mesh mesh = twoTriangles();
  mesh.face_colors.resize(2, 3);
  mesh.face_colors << 1, 0, 0, 0, 0, 1;
  mesh.shading = Shading::kFlat;
  scene.meshes.push_back(mesh);
  const SceneGeometry geometry = buildSceneGeometry(scene);
  ASSERT_EQ(geometry.mesh_vertices.size(), 6u);
  ASSERT_EQ(geometry.mesh_draws.size(), 1u);
  EXPECT_EQ(geometry.mesh_draws[0].count, 6);
  for (int corner = 0; corner < 3; ++corner) {
    EXPECT_EQ(geometry.mesh_vertices[static_cast<size_t>(corner)].color[0], 255);
    EXPECT_EQ(geometry.mesh_vertices[static_cast<size_t>(corner)].color[2], 0);
    EXPECT_FLOAT_EQ(geometry.mesh_vertices[static_cast<size_t>(corner)].normal[2], 1.0f);
    EXPECT_EQ(geometry.mesh_vertices[static_cast<size_t>(3 + corner)].color[2], 255);
  }
  // The second face tilts, so its flat normal differs from the first's.
  EXPECT_LT(geometry.mesh_vertices[3].normal[2], 0.99f);
}

TEST(SceneGeometry, FloatVerticesConvert) {
  Eigen::Matrix<float, Eigen::Dynamic, 3> floats(2, 3);
  floats << 1.5f, 2, 3, 4, 5, 6;
  const Points points = toPoints(floats);
  EXPECT_EQ(points(0, 0), 1.5);
  EXPECT_EQ(points(1, 2), 6.0);
}

TEST(SceneGeometry, SmoothNormalsAverageAroundAVertex) {
  Scene scene;
  scene.meshes.push_back(twoTriangles());
  const SceneGeometry geometry = buildSceneGeometry(scene);
  // Vertex 0 is shared by both faces: its smooth normal is the same in both.
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(geometry.mesh_vertices[0].normal[k], geometry.mesh_vertices[3].normal[k]);
  }
}

TEST(SceneGeometry, RejectsMalformedMeshes) {
  Scene scene;
  scene.meshes.push_back(twoTriangles());
  scene.meshes[0].triangles(1, 2) = 4;
  EXPECT_THROW(buildSceneGeometry(scene), std::invalid_argument);
  scene.meshes[0] = twoTriangles();
  scene.meshes[0].vertex_colors = Colors::Zero(3, 3);
  EXPECT_THROW(buildSceneGeometry(scene), std::invalid_argument);
  scene.meshes[0].vertex_colors = Colors::Zero(4, 3);
  scene.meshes[0].face_colors = Colors::Zero(2, 3);
  EXPECT_THROW(buildSceneGeometry(scene), std::invalid_argument) << "both colour kinds";
  scene.meshes[0] = twoTriangles();
  scene.meshes[0].vertices(0, 0) = INFINITY;
  EXPECT_THROW(buildSceneGeometry(scene), std::invalid_argument);
  scene.meshes[0] = twoTriangles();
  scene.meshes[0].opacity = 1.5f;
  EXPECT_THROW(buildSceneGeometry(scene), std::invalid_argument);
}

TEST(SceneGeometry, GlyphsBecomeInstances) {
  Scene scene;
  scene.spheres.push_back({Eigen::Vector3d(1, 2, 3), 0.5, Rgb(1, 0, 0)});
  scene.spheres.push_back({Eigen::Vector3d(1, 2, 3), 0.0, Rgb(1, 0, 0)});  // nothing to draw
  scene.arrows.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2), 1.0, Rgb::Ones()});
  scene.segments.push_back(
      {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.1, WidthUnit::kWorld, Rgb::Ones()});
  scene.segments.push_back(
      {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 2.0, WidthUnit::kPixels, Rgb::Ones()});
  scene.points.push_back({Eigen::Vector3d::Zero(), 5.0, Rgb::Ones()});
  scene.grippers.push_back(ParallelGripper{});
  const SceneGeometry geometry = buildSceneGeometry(scene);
  ASSERT_EQ(geometry.glyphs[kGlyphSphere].size(), 1u);
  const GlyphInstance& sphere = geometry.glyphs[kGlyphSphere][0];
  EXPECT_FLOAT_EQ(sphere.model_rows[0], 0.5f);
  EXPECT_FLOAT_EQ(sphere.model_rows[3], 1.0f);
  EXPECT_FLOAT_EQ(sphere.model_rows[7], 2.0f);
  EXPECT_FLOAT_EQ(sphere.model_rows[11], 3.0f);
  EXPECT_FLOAT_EQ(sphere.normal_columns[0], 2.0f);
  EXPECT_EQ(geometry.glyphs[kGlyphCylinder].size(), 2u) << "arrow shaft and world segment";
  EXPECT_EQ(geometry.glyphs[kGlyphCone].size(), 1u);
  EXPECT_EQ(geometry.glyphs[kGlyphBox].size(), 3u);
  ASSERT_EQ(geometry.screen_segments.size(), 1u);
  EXPECT_FLOAT_EQ(geometry.screen_segments[0].half_width_pixels, 1.0f);
  ASSERT_EQ(geometry.screen_points.size(), 1u);
  EXPECT_FLOAT_EQ(geometry.screen_points[0].half_width_pixels, 2.5f);

  // The unit cone's apex (0, 0, 1) lands at origin + length * unit direction.
  const GlyphInstance& cone = geometry.glyphs[kGlyphCone][0];
  const Eigen::Vector3f tip(cone.model_rows[2] + cone.model_rows[3],
                            cone.model_rows[6] + cone.model_rows[7],
                            cone.model_rows[10] + cone.model_rows[11]);
  EXPECT_LT((tip - Eigen::Vector3f(0, 0, 1)).norm(), 1e-6f);
}

}  // namespace
}  // namespace dk::render
