#include "app/figures/kernel_regions.h"

#include <string>

#include "app/figures/figure_style.h"
#include "app/figures/figure_text.h"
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
  return kernelFaceColors(a, d, kernelColor);
}

std::vector<SurfaceLabel> kernelRegionLabels(const Analysis& a) {
  std::vector<SurfaceLabel> labels;
  for (const DirectionKernel& k : a.grasps.snr.kernels) {
    if (k.id >= kNamedKernels) break;
    const int node = regionLabelNode(a, k.id);
    if (node < 0) continue;
    labels.push_back(
        {{nodePosition(a, node), kernelName(k.id), Rgb(0.1f, 0.1f, 0.1f)}, nodeNormal(a, node)});
  }
  return labels;
}

std::vector<LegendEntry> kernelLegend(const Analysis& a) {
  std::vector<LegendEntry> legend;
  const auto& kernels = a.grasps.snr.kernels;
  double rest = 0;
  for (const DirectionKernel& k : kernels) {
    if (k.id < kNamedKernels)
      legend.push_back(
          {kernelColor(k.id), kernelName(k.id) + " " + percentText(k.amplitude_percent)});
    else
      rest += k.amplitude_percent;
  }
  // std::string("+"): GCC 12 at -O3 warns (falsely) of an overflow in "+" + std::string.
  if (static_cast<int>(kernels.size()) > kNamedKernels)
    legend.push_back({lighten(render::noneColor(), 0.5f),
                      std::string("+") + std::to_string(kernels.size() - kNamedKernels) +
                          " more, " + percentText(rest)});
  return legend;
}

}  // namespace dk
