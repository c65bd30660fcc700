#include "tests/app/support/finger_obj.h"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <utility>
#include <vector>

namespace dk::test {

std::filesystem::path writeFingeredSphereObj(const std::string& stem, double finger_radius,
                                             double finger_length) {
  const double pi = std::numbers::pi;
  // The profile (r, z) from the south pole up to the finger's tip, poles left out.
  std::vector<std::pair<double, double>> profile;
  const double theta_c = std::asin(finger_radius);
  constexpr int kSphereRings = 60, kTubeRings = 40, kCapRings = 8, kSegments = 48;
  for (int i = 1; i <= kSphereRings; ++i) {
    const double theta = pi - (pi - theta_c) * i / kSphereRings;
    profile.push_back({std::sin(theta), std::cos(theta)});
  }
  const double z0 = std::cos(theta_c);
  for (int i = 1; i <= kTubeRings; ++i)
    profile.push_back({finger_radius, z0 + finger_length * i / kTubeRings});
  for (int i = 1; i < kCapRings; ++i) {
    const double a = 0.5 * pi * i / kCapRings;
    profile.push_back(
        {finger_radius * std::cos(a), z0 + finger_length + finger_radius * std::sin(a)});
  }
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".obj");
  std::ofstream out(path);
  out.precision(17);
  out << "v 0 0 -1\n";
  for (const auto& [r, z] : profile)
    for (int j = 0; j < kSegments; ++j) {
      const double phi = 2 * pi * j / kSegments;
      out << "v " << r * std::cos(phi) << " " << r * std::sin(phi) << " " << z << "\n";
    }
  out << "v 0 0 " << z0 + finger_length + finger_radius << "\n";
  const int rings = static_cast<int>(profile.size());
  auto at = [&](int i, int j) { return 2 + i * kSegments + (j % kSegments); };  // 1-based
  const int tip = 2 + rings * kSegments;
  for (int j = 0; j < kSegments; ++j) out << "f 1 " << at(0, j + 1) << " " << at(0, j) << "\n";
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      out << "f " << at(i, j) << " " << at(i, j + 1) << " " << at(i + 1, j + 1) << "\n";
      out << "f " << at(i, j) << " " << at(i + 1, j + 1) << " " << at(i + 1, j) << "\n";
    }
  for (int j = 0; j < kSegments; ++j)
    out << "f " << tip << " " << at(rings - 1, j) << " " << at(rings - 1, j + 1) << "\n";
  return path;
}

}  // namespace dk::test
