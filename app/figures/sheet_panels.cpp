#include "app/figures/sheet_panels.h"

namespace dk {

std::vector<std::function<Panel()>> sheetPanelBuilders(const Analysis& a, const ObjectDisplay& d) {
  return {[&a, &d] { return inputPanel(a, d); },
          [&a, &d] { return modelPanel(a, d); },
          [&a, &d] { return votesPanel(a, d); },
          [&a, &d] { return kernelSpherePanel(a, d); },
          [&a, &d] { return kernelRegionsPanel(a, d); },
          [&a, &d] { return coneCurvaturePanel(a, d, 2); },
          [&a, &d] { return coneCurvaturePanel(a, d, 5); },
          [&a, &d] { return coneCurvaturePanel(a, d, 10); },
          [&a, &d] { return safetyWavefrontsPanel(a, d); },
          [&a, &d] { return bestGraspPanel(a, d); },
          [&a, &d] { return kernelPairsPanel(a, d); },
          [&a, &d] { return rankingPanel(a, d); }};
}

}  // namespace dk
