#include "app/figures/kernel_palette.h"

#include <algorithm>
#include <numeric>

#include "render/scene/colormaps.h"

namespace dk {

namespace {

using render::Rgb;

constexpr int kLargest = 12;               // always named
constexpr double kSignificantPercent = 2;  // named too, while colours last
constexpr int kCandidates = 10;            // the candidate images' default

Rgb fromHex(int hex) { return Rgb((hex >> 16) & 255, (hex >> 8) & 255, hex & 255) / 255.0f; }

}  // namespace

// Kelly (1965), "Twenty-two colors of maximum contrast", in his order (the first are the most
// distinct); left out: white, black, grey (no kernel, not reached), buff (too near the neutral
// tan), orange yellow and greenish yellow (shaded, they pass for the yellow), red and reddish
// orange (contacts, bridges).
const std::vector<Rgb>& KernelPalette::distinctColors() {
  static const std::vector<Rgb> colors = [] {
    std::vector<Rgb> out;
    for (int hex : {0xF3C300, 0x875692, 0xF38400, 0xA1CAF1, 0x008856, 0xE68FAC, 0x0067A5, 0xF99379,
                    0x604E97, 0xB3446C, 0x882D17, 0x8DB600, 0x654522, 0x2B3D26})
      out.push_back(fromHex(hex));
    return out;
  }();
  return colors;
}

// A light tan: desaturated, yet told from the greys of "no kernel" and "not reached" by hue.
Rgb KernelPalette::neutralColor() { return Rgb(0.87f, 0.82f, 0.7f); }
Rgb KernelPalette::outlineColor() { return Rgb(0.35f, 0.33f, 0.3f); }

KernelPalette::KernelPalette(const Analysis& a) {
  const auto& kernels = a.grasps.snr.kernels;
  const int count = static_cast<int>(kernels.size());
  slot_.assign(static_cast<size_t>(count), -1);
  std::vector<int> by_amplitude(static_cast<size_t>(count));
  std::iota(by_amplitude.begin(), by_amplitude.end(), 0);
  std::stable_sort(by_amplitude.begin(), by_amplitude.end(), [&](int i, int j) {
    return kernels[static_cast<size_t>(i)].votes > kernels[static_cast<size_t>(j)].votes;
  });
  std::vector<int> wanted;
  const auto& node_kernel = a.grasps.snr.node_kernel;
  const auto& top = a.grasps.search.top;
  auto graspKernels = [&](size_t rank) {
    for (int node : {top[rank].p, top[rank].q})
      wanted.push_back(node_kernel[static_cast<size_t>(node)]);
  };
  if (!top.empty()) graspKernels(0);
  for (int i = 0; i < std::min(kLargest, count); ++i)
    wanted.push_back(by_amplitude[static_cast<size_t>(i)]);
  for (size_t r = 1; r < std::min<size_t>(kCandidates, top.size()); ++r) graspKernels(r);
  for (int k : by_amplitude)
    if (kernels[static_cast<size_t>(k)].amplitude_percent >= kSignificantPercent)
      wanted.push_back(k);
  const int colors = static_cast<int>(distinctColors().size());
  for (int k : wanted) {
    if (k < 0 || k >= count || slot_[static_cast<size_t>(k)] >= 0) continue;
    if (static_cast<int>(named_.size()) >= colors) break;
    named_.push_back(k);
    slot_[static_cast<size_t>(k)] = 0;  // its colour follows from its place by amplitude below
  }
  // Colours by amplitude: the largest kernel takes Kelly's first colour whatever was named why.
  std::stable_sort(named_.begin(), named_.end(), [&](int i, int j) {
    return kernels[static_cast<size_t>(i)].votes > kernels[static_cast<size_t>(j)].votes;
  });
  for (size_t i = 0; i < named_.size(); ++i)
    slot_[static_cast<size_t>(named_[i])] = static_cast<int>(i);
}

Rgb KernelPalette::color(int kernel) const {
  if (kernel < 0) return render::noneColor();
  if (!named(kernel)) return neutralColor();
  return distinctColors()[static_cast<size_t>(slot_[static_cast<size_t>(kernel)])];
}

bool KernelPalette::named(int kernel) const {
  return kernel >= 0 && kernel < static_cast<int>(slot_.size()) &&
         slot_[static_cast<size_t>(kernel)] >= 0;
}

}  // namespace dk
