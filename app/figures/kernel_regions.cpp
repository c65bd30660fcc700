#include "app/figures/kernel_regions.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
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
  // are matched by position, not by index. Sorting (not maps) keeps this to a few tens of ms
  // on a scan's few hundred thousand triangles.
  std::vector<int> order(static_cast<size_t>(v.rows()));
  std::iota(order.begin(), order.end(), 0);
  const auto position = [&](int i) { return std::array<double, 3>{v(i, 0), v(i, 1), v(i, 2)}; };
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return std::make_pair(position(i), i) < std::make_pair(position(j), j);
  });
  std::vector<int> id(static_cast<size_t>(v.rows()));
  for (size_t k = 0, next = 0; k < order.size(); ++k) {
    if (k > 0 && position(order[k]) != position(order[k - 1])) ++next;
    id[static_cast<size_t>(order[k])] = static_cast<int>(next);
  }
  struct HalfEdge {
    std::uint64_t key;  // (low id, high id)
    int face, from, to;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(static_cast<size_t>(3 * d.mesh.triangles.rows()));
  for (Eigen::Index f = 0; f < d.mesh.triangles.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int i = d.mesh.triangles(f, c), j = d.mesh.triangles(f, (c + 1) % 3);
      const auto [lo, hi] = std::minmax(id[static_cast<size_t>(i)], id[static_cast<size_t>(j)]);
      edges.push_back({(static_cast<std::uint64_t>(lo) << 32) | static_cast<std::uint32_t>(hi),
                       static_cast<int>(f), i, j});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  std::vector<render::Segment> out;
  const double lift = 0.002 * d.frame.radius;
  for (size_t k = 1; k < edges.size(); ++k) {
    const HalfEdge& e = edges[k];
    if (e.key != edges[k - 1].key || (k >= 2 && edges[k - 2].key == e.key)) continue;
    if (labels[static_cast<size_t>(edges[k - 1].face)] == labels[static_cast<size_t>(e.face)])
      continue;
    render::Segment s;
    s.a = v.row(e.from).transpose() + lift * d.mesh.vertex_normals.row(e.from).transpose();
    s.b = v.row(e.to).transpose() + lift * d.mesh.vertex_normals.row(e.to).transpose();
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
