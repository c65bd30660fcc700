#include "app/figures/kernel_regions.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>

#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
#include "app/figures/kernel_palette.h"
#include "render/scene/colormaps.h"

namespace dk {

namespace {

using render::Rgb;
using Vec3 = Eigen::Vector3d;

// A node of kernel k's region near the region's middle, for its label; -1 for an empty region.
int regionLabelNode(const Analysis& a, int k) {
  const std::vector<int>& region = a.grasps.snr.kernels[static_cast<size_t>(k)].region;
  if (region.empty()) return -1;
  Vec3 mean = Vec3::Zero();
  for (int node : region) mean += nodePosition(a, node);
  mean /= static_cast<double>(region.size());
  int best = region.front();
  double best_distance = 1e300;
  for (int node : region) {
    const double distance = (nodePosition(a, node) - mean).squaredNorm();
    if (distance < best_distance) {
      best_distance = distance;
      best = node;
    }
  }
  return best;
}

}  // namespace

render::Colors kernelFaceColors(const Analysis& a, const ObjectDisplay& d,
                                const std::function<Rgb(int kernel)>& color_of) {
  const std::vector<int> labels = carryLabelsToFaces(d, a.grasps.snr.node_kernel);
  render::Colors colors(static_cast<Eigen::Index>(labels.size()), 3);
  for (size_t f = 0; f < labels.size(); ++f) {
    const int k = labels[f];
    const Rgb c = k == -2 ? uncoveredColor() : color_of(k);
    colors.row(static_cast<Eigen::Index>(f)) = c.transpose();
  }
  return colors;
}

render::Colors kernelRegionColors(const Analysis& a, const ObjectDisplay& d) {
  const KernelPalette palette(a);
  return kernelFaceColors(a, d, [&](int k) { return palette.color(k); });
}

std::vector<render::Segment> kernelRegionOutlines(const Analysis& a, const ObjectDisplay& d) {
  const std::vector<int> labels = carryLabelsToFaces(d, a.grasps.snr.node_kernel);
  const render::Points& v = d.mesh.vertices;
  // The display mesh is split at creases: the copies of a vertex share its position, so edges
  // are matched by position, not by index.
  std::map<std::array<double, 3>, int> ids;
  std::vector<int> id(static_cast<size_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i)
    id[static_cast<size_t>(i)] =
        ids.emplace(std::array<double, 3>{v(i, 0), v(i, 1), v(i, 2)}, static_cast<int>(ids.size()))
            .first->second;
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (low id, high id) -> (face, vertex)
  std::vector<render::Segment> out;
  const double lift = 0.002 * d.frame.radius;
  for (Eigen::Index f = 0; f < d.mesh.triangles.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int i = d.mesh.triangles(f, c), j = d.mesh.triangles(f, (c + 1) % 3);
      const int a_id = id[static_cast<size_t>(i)], b_id = id[static_cast<size_t>(j)];
      const auto key = std::minmax(a_id, b_id);
      const auto [it, inserted] = edges.emplace(key, std::make_pair(static_cast<int>(f), i));
      if (inserted) continue;
      if (labels[static_cast<size_t>(it->second.first)] == labels[static_cast<size_t>(f)]) continue;
      render::Segment s;
      s.a = v.row(i).transpose() + lift * d.mesh.vertex_normals.row(i).transpose();
      s.b = v.row(j).transpose() + lift * d.mesh.vertex_normals.row(j).transpose();
      s.width = 1.0;
      s.color = KernelPalette::outlineColor();
      out.push_back(s);
    }
  return out;
}

std::vector<SurfaceLabel> kernelRegionLabels(const Analysis& a) {
  const KernelPalette palette(a);
  std::vector<int> order;
  const auto& top = a.grasps.search.top;
  if (!top.empty())
    for (int node : {top.front().p, top.front().q})
      order.push_back(a.grasps.snr.node_kernel[static_cast<size_t>(node)]);
  for (int k : palette.namedKernels()) order.push_back(k);
  std::vector<SurfaceLabel> labels;
  std::vector<char> done(a.grasps.snr.kernels.size(), 0);
  for (int k : order) {
    if (k < 0 || done[static_cast<size_t>(k)]) continue;
    done[static_cast<size_t>(k)] = 1;
    const int node = regionLabelNode(a, k);
    if (node < 0) continue;
    labels.push_back(
        {{nodePosition(a, node), kernelName(k), Rgb(0.1f, 0.1f, 0.1f)}, nodeNormal(a, node)});
  }
  return labels;
}

std::vector<LegendEntry> kernelLegend(const Analysis& a) {
  const KernelPalette palette(a);
  const auto& kernels = a.grasps.snr.kernels;
  std::vector<LegendEntry> legend;
  for (int k : palette.namedKernels())
    legend.push_back(
        {palette.color(k),
         kernelName(k) + " " + percentText(kernels[static_cast<size_t>(k)].amplitude_percent)});
  double rest = 0;
  int others = 0;
  for (const DirectionKernel& k : kernels)
    if (!palette.named(k.id)) {
      rest += k.amplitude_percent;
      ++others;
    }
  if (others > 0)
    legend.push_back({KernelPalette::neutralColor(),
                      std::to_string(others) + " other kernels, " + percentText(rest)});
  return legend;
}

}  // namespace dk
