#include "core/mesh/normalization.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace dk {
namespace {

// A closed surface enclosing less than this fraction of diagonal^3 is flat or self-cancelling
// (e.g. a doubled sheet): its volume centroid would be dominated by rounding.
constexpr double kNegligibleVolumeRelative = 1e-9;

}  // namespace

Eigen::Vector3d Normalization::toUnit(const Eigen::Vector3d& p_input) const {
  return (p_input - centroid) * scale;
}

Eigen::Vector3d Normalization::toInput(const Eigen::Vector3d& p_unit) const {
  return p_unit / scale + centroid;
}

double Normalization::lengthToInput(double unit_length) const { return unit_length / scale; }

Normalization computeNormalization(const TriangleMesh& mesh_input, bool closed_and_oriented) {
  if (mesh_input.triangleCount() == 0) {
    throw std::invalid_argument("computeNormalization: the mesh has no triangles");
  }
  Eigen::AlignedBox3d box;
  for (int i = 0; i < mesh_input.vertexCount(); ++i) {
    box.extend(mesh_input.vertices.row(i).transpose());
  }
  // Sums are taken about the box centre so that a mesh far from the origin keeps its precision.
  const Eigen::Vector3d r_input = box.center();
  const double diagonal = box.diagonal().norm();

  double volume = 0.0;
  Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  Eigen::Vector3d area_moment = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh_input.triangleCount(); ++f) {
    const Eigen::Vector3d a =
        mesh_input.vertices.row(mesh_input.triangles(f, 0)).transpose() - r_input;
    const Eigen::Vector3d b =
        mesh_input.vertices.row(mesh_input.triangles(f, 1)).transpose() - r_input;
    const Eigen::Vector3d c =
        mesh_input.vertices.row(mesh_input.triangles(f, 2)).transpose() - r_input;
    // Tetrahedron (r, a, b, c): signed volume and centroid (r + a + b + c) / 4, r at the origin.
    const double tet_volume = a.dot(b.cross(c)) / 6.0;
    volume += tet_volume;
    volume_moment += tet_volume * (a + b + c) / 4.0;
    const double tri_area = 0.5 * (b - a).cross(c - a).norm();
    area += tri_area;
    area_moment += tri_area * (a + b + c) / 3.0;
  }

  Normalization normalization;
  const bool use_volume =
      closed_and_oriented &&
      std::abs(volume) > kNegligibleVolumeRelative * diagonal * diagonal * diagonal;
  if (use_volume) {
    normalization.centroid = r_input + volume_moment / volume;
  } else if (area > 0.0) {
    normalization.centroid = r_input + area_moment / area;
  } else {
    normalization.centroid = r_input;
  }

  double farthest = 0.0;
  for (int i = 0; i < mesh_input.vertexCount(); ++i) {
    farthest = std::max(farthest,
                        (mesh_input.vertices.row(i).transpose() - normalization.centroid).norm());
  }
  if (!(farthest > 0.0) || !std::isfinite(farthest)) {
    throw std::invalid_argument("computeNormalization: the mesh has zero or non-finite extent");
  }
  normalization.scale = 1.0 / farthest;
  return normalization;
}

TriangleMesh normalized(const TriangleMesh& mesh_input, const Normalization& normalization) {
  TriangleMesh mesh_unit;
  mesh_unit.triangles = mesh_input.triangles;
  mesh_unit.vertices.resize(mesh_input.vertexCount(), 3);
  for (int i = 0; i < mesh_input.vertexCount(); ++i) {
    mesh_unit.vertices.row(i) = normalization.toUnit(mesh_input.vertices.row(i).transpose());
  }
  return mesh_unit;
}

}  // namespace dk
