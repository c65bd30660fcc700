#include "app/files/model_ply.h"

#include <cstdio>

namespace dk {

std::string modelPly(const MwsModel& model, const Normalization& normalization) {
  const int n = model.nodeCount();
  std::string out;
  out.reserve(static_cast<size_t>(n) * 96);
  out += "ply\nformat ascii 1.0\ncomment dkgrasp TR model, input frame\n";
  out += "element vertex " + std::to_string(n) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "property double nx\nproperty double ny\nproperty double nz\n";
  out += "property double fit_distance\nproperty double cone_curvature_2\n";
  out += "element face " + std::to_string(model.sphere.patchCount()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  char line[320];
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = normalization.toInput(model.positions().row(i).transpose());
    const Eigen::Vector3d nr = model.normals.row(i);
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.9g %.9g %.9g %.9g %.9g\n", p.x(), p.y(),
                  p.z(), nr.x(), nr.y(), nr.z(),
                  normalization.lengthToInput(model.fit.node_distance[i]),
                  model.cone_curvature(i, 1));
    out += line;
  }
  for (const auto& patch : model.sphere.patches) {
    out += std::to_string(patch.size());
    for (int node : patch) out += " " + std::to_string(node);
    out += "\n";
  }
  return out;
}

}  // namespace dk
