// Which kernels the figures tell apart: the significant ones (>= 2 % of the votes, or among the
// 12 largest) and the kernels of the grasps shown each get a colour of their own, used for
// nothing else; every other kernel shares one neutral colour, so that colour -> kernel is never
// ambiguous however many kernels there are.
#pragma once

#include <vector>

#include "app/pipeline/analysis.h"
#include "render/scene/scene.h"

namespace dk {

/// The kernels' colours of one analysis.
class KernelPalette {
 public:
  /// The distinct colours, as many kernels as can be told apart (Kelly's colours of maximum
  /// contrast without the greys, white, black and the reds of contacts and bridges).
  static const std::vector<render::Rgb>& distinctColors();
  /// The neutral colour of every kernel that is not named: a light tan, unlike the "no kernel"
  /// grey (noneColor) and the "not reached" white.
  static render::Rgb neutralColor();
  /// The outline between regions.
  static render::Rgb outlineColor();

  /// Named, in this order while there are colours: the kernels of the best grasp, the 12
  /// largest, the kernels of the other ranked grasps shown as candidates (the first 10), then
  /// every other kernel holding >= 2 % of the votes.
  explicit KernelPalette(const Analysis& analysis);

  /// Kernel `kernel`'s colour: its own if named, neutralColor() if not, noneColor() for < 0.
  render::Rgb color(int kernel) const;
  /// Whether `kernel` has a colour of its own.
  bool named(int kernel) const;
  /// The named kernels, by amplitude, largest first.
  const std::vector<int>& namedKernels() const { return named_; }

 private:
  std::vector<int> slot_;  ///< per kernel id: index into distinctColors(), -1 if neutral
  std::vector<int> named_;
};

}  // namespace dk
