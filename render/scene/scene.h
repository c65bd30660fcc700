// What the renderer draws: plain structs of Eigen arrays, all positions in one world frame.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dk::render {

/// Rows of 3D points, one per row (the same type as dk::Points in core/).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// Rows of vertex indices, one triangle per row.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// Rows of RGB colours, components in [0, 1] (sRGB-encoded, as written to the image).
using Colors = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// One RGB colour, components in [0, 1].
using Rgb = Eigen::Vector3f;

/// Any N x 3 Eigen matrix (float or double, either storage order) as Points.
template <typename Derived>
Points toPoints(const Eigen::MatrixBase<Derived>& rows) {
  return rows.template cast<double>();
}

/// How normals vary across a triangle.
enum class Shading {
  kSmooth,  ///< per-vertex normals (given, or area-weighted averages of the face normals)
  kFlat,    ///< one normal per face: facets stay visible
};

/// A triangle mesh with optional per-element colours. Float vertex data: see toPoints().
struct Mesh {
  Points vertices;       ///< V x 3 positions, world frame
  Triangles triangles;   ///< F x 3 indices into `vertices`
  Points vertex_normals;  ///< V x 3 normals for smooth shading, or empty to compute them
  Colors vertex_colors;   ///< V x 3 colours interpolated across faces, or empty
  Colors face_colors;     ///< F x 3 colours, one per face, or empty (not with vertex_colors)
  Rgb color{0.75f, 0.75f, 0.75f};      ///< colour of the whole mesh when no per-element colours
  Shading shading = Shading::kSmooth;  ///< smooth or flat normals
  float opacity = 1.0f;         ///< 1 opaque; below 1 blended over what is behind, drawn last
  float wireframe_width = 0.0f;  ///< edge lines in pixels drawn over the faces; 0 for none
  Rgb wireframe_color{0.15f, 0.15f, 0.15f};  ///< colour of those edge lines
};

/// A sphere glyph.
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< world frame
  double radius = 1.0;                               ///< world units
  Rgb color{0.8f, 0.3f, 0.2f};                       ///< surface colour
};

/// The unit a width is given in.
enum class WidthUnit {
  kWorld,   ///< world units: a segment becomes a cylinder of that diameter
  kPixels,  ///< pixels on the image: a flat band facing the camera
};

/// A straight segment between two points.
struct Segment {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< one end, world frame
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< other end, world frame
  double width = 2.0;                           ///< diameter, in `width_unit`
  WidthUnit width_unit = WidthUnit::kPixels;    ///< world units or pixels
  Rgb color{0.1f, 0.1f, 0.1f};                  ///< colour
};

/// An arrow: a cylindrical shaft ending in a cone, the tip at origin + length * direction.
struct Arrow {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      ///< tail, world frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< need not be unit; zero draws nothing
  double length = 1.0;                                   ///< tail to tip, world units
  Rgb color{0.2f, 0.4f, 0.8f};                           ///< colour
  double shaft_radius = 0.0;  ///< world units; 0 picks 2.5% of the length
  double head_length = 0.0;   ///< world units; 0 picks 25% of the length
  double head_radius = 0.0;   ///< world units; 0 picks 2.4 times the shaft radius
};

/// A two-finger parallel-jaw hand: a finger box outside each of the two contact points, and a
/// palm bar joining the fingers behind them (on the side the hand comes from).
struct ParallelGripper {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();          ///< first contact, world frame
  Eigen::Vector3d q = Eigen::Vector3d::UnitX();         ///< second contact, world frame
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< direction the hand moves in; only
                                                        ///< its part orthogonal to q - p counts
  double finger_width = 0.02;     ///< finger extent orthogonal to q - p and to the approach, world
  double finger_depth = 0.04;     ///< finger extent along the approach, world units
  double finger_thickness = 0.0;  ///< finger extent along q - p; 0 picks 30% of finger_width
  double tip_overshoot = 0.25;    ///< fraction of finger_depth the tips reach past the contacts
  Rgb color{0.35f, 0.35f, 0.4f};  ///< colour of fingers and palm
};

/// A round dot of fixed size on the image.
struct Point {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world frame
  double size = 6.0;                                   ///< diameter in pixels
  Rgb color{0.1f, 0.1f, 0.1f};                         ///< colour
};

/// A solid box: a part of a gripper as it was checked, at its pose.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        ///< world frame
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();      ///< unit edge directions, as columns
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< half edge lengths along `axes`
  Rgb color{0.35f, 0.35f, 0.4f};                           ///< colour
};

/// Everything drawn in one picture. A value type: build it, hand it to Renderer::render.
struct Scene {
  std::vector<Mesh> meshes;               ///< triangle meshes
  std::vector<Sphere> spheres;            ///< sphere glyphs (instanced)
  std::vector<Segment> segments;          ///< line segments
  std::vector<Arrow> arrows;              ///< arrow glyphs
  std::vector<ParallelGripper> grippers;  ///< parallel-jaw hand glyphs
  std::vector<Box> boxes;                 ///< solid boxes
  std::vector<Point> points;              ///< fixed-size dots
};

/// A sphere enclosing geometry: centre in the world frame, radius in world units.
struct BoundingSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< world frame
  double radius = 0.0;                               ///< world units; 0 for an empty scene
};

/// A sphere enclosing everything in `scene` (glyph extents included; pixel sizes ignored):
/// centred on the bounding box, so it is at most sqrt(3) times the smallest one.
BoundingSphere boundingSphere(const Scene& scene);

}  // namespace dk::render
