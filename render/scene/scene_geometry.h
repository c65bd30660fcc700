// Turning a Scene into the flat arrays the renderer uploads. No GL here, so it is testable
// on its own. Internal to render/.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/scene/scene.h"

namespace dk::render {

/// One corner of a triangle of the mesh soup (three per triangle, no sharing).
struct SoupVertex {
  float position[3];      ///< world frame
  float normal[3];        ///< world frame, unit or zero
  std::uint8_t color[4];  ///< RGBA
};

/// The part of the soup that one mesh occupies, and how it is drawn.
struct MeshDraw {
  int first = 0;                                     ///< index of the first soup vertex
  int count = 0;                                     ///< number of soup vertices (3 per triangle)
  float opacity = 1.0f;                              ///< Mesh::opacity
  float wireframe_width = 0.0f;                      ///< Mesh::wireframe_width, pixels
  Rgb wireframe_color = Rgb::Zero();                 ///< Mesh::wireframe_color
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< bounding-box centre, for sorting
};

/// One instance of a unit glyph mesh: an affine map and a colour.
struct GlyphInstance {
  float model_rows[12];     ///< rows of the 3x4 map unit -> world
  float normal_columns[9];  ///< columns of the inverse transpose of its linear part
  std::uint8_t color[4];   ///< RGBA
};

/// One segment or point drawn at a size in pixels.
struct ScreenInstance {
  float start[3];         ///< world frame
  float end[3];           ///< world frame; equal to start for a point
  float half_width_pixels;  ///< half the width or diameter, pixels
  std::uint8_t color[4];  ///< RGBA
};

/// The unit meshes glyphs are instanced from.
enum GlyphKind : int { kGlyphSphere, kGlyphCylinder, kGlyphCone, kGlyphBox, kGlyphKindCount };

/// All of a scene, flattened.
struct SceneGeometry {
  std::vector<SoupVertex> mesh_vertices;  ///< every mesh's soup, one after the other
  std::vector<MeshDraw> mesh_draws;       ///< one per non-empty mesh, in scene order
  std::array<std::vector<GlyphInstance>, kGlyphKindCount> glyphs;  ///< by unit mesh
  std::vector<ScreenInstance> screen_segments;                     ///< pixel-width segments
  std::vector<ScreenInstance> screen_points;                       ///< points
};

/// Flattens `scene`; throws std::invalid_argument naming the element for malformed input
/// (index out of range, wrong colour count, non-finite coordinate, negative size).
SceneGeometry buildSceneGeometry(const Scene& scene);

}  // namespace dk::render
