#include "app/files/pose_export.h"

#include <cstdio>

#include "app/files/analysis_json.h"

namespace dk {

namespace {

std::string digits(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

std::string posesCsv(const Analysis& a) {
  std::string out = "rank,quality,epsilon,opening";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out += ",T" + std::to_string(r) + std::to_string(c);
  out += "\n";
  int rank = 0;
  for (const Grasp& g : a.grasps.search.top) {
    ++rank;
    const auto approach = a.approaches.find({g.p, g.q});
    if (approach == a.approaches.end() || !approach->second.found()) continue;
    const auto epsilon = a.epsilon.find({g.p, g.q});
    out += std::to_string(rank) + "," + digits(g.quality.quality) + "," +
           (epsilon != a.epsilon.end() ? digits(epsilon->second) : std::string()) + "," +
           digits(a.normalization.lengthToInput(approach->second.opening));
    const Eigen::Matrix4d T = poseToInput(a, approach->second.pose);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out += "," + digits(T(r, c));
    out += "\n";
  }
  return out;
}

}  // namespace dk
