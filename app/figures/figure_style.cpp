#include "app/figures/figure_style.h"

#include "render/scene/colormaps.h"

namespace dk {

using render::Rgb;

Rgb contactColor() { return Rgb(0.92f, 0.02f, 0.02f); }
Rgb foldedColor() { return Rgb(0.9f, 0.0f, 0.9f); }
// Red-orange: a hue viridis (02-model's map) never takes, so a bridge cannot pass for a large
// distance.
Rgb bridgingColor() { return Rgb(1.0f, 0.2f, 0.0f); }
Rgb objectColor() { return Rgb(0.86f, 0.87f, 0.9f); }
Rgb uncoveredColor() { return Rgb(0.93f, 0.93f, 0.93f); }

Rgb lighten(const Rgb& color, float amount) { return color + amount * (Rgb::Ones() - color); }

// Paul Tol's "bright" scheme.
Rgb pairColor(int i) {
  static const int kBright[6][3] = {{68, 119, 170},  {34, 136, 51},  {204, 187, 68},
                                    {102, 204, 238}, {170, 51, 119}, {238, 102, 119}};
  const int* c = kBright[i % 6];
  return Rgb(c[0], c[1], c[2]) / 255.0f;
}

Rgb normalColor() { return Rgb(0.12f, 0.3f, 0.78f); }
Rgb pqLineColor() { return Rgb(0.08f, 0.08f, 0.08f); }
Rgb gripperColor() { return Rgb(0.38f, 0.39f, 0.45f); }
Rgb inputWireColor() { return Rgb(0.18f, 0.18f, 0.2f); }
// Light: it lies over viridis, which is dark where the fit is good.
Rgb modelWireColor() { return Rgb(0.82f, 0.82f, 0.85f); }
Rgb votedColor() { return Rgb(0.7f, 0.7f, 0.7f); }
Rgb unvotedColor() { return Rgb(0.95f, 0.95f, 0.95f); }
Rgb lastCompleteColor() { return Rgb(0.0f, 0.0f, 0.0f); }
Rgb incompleteColor() { return Rgb(0.55f, 0.55f, 0.55f); }
Rgb breakColor() { return Rgb(0.12f, 0.12f, 0.12f); }

render::Colors mapThroughBar(const Eigen::VectorXd& values, const render::ColorBarOptions& bar) {
  return render::mapScalars(bar.colormap, values, bar.range);
}

Rgb mapThroughBar(double value, const render::ColorBarOptions& bar) {
  return render::mapScalar(bar.colormap, value, bar.range);
}

}  // namespace dk
