#include "tests/app/support/sphere_obj.h"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace dk::test {

std::filesystem::path writeUvSphereObj(const std::string& stem, int rings, int segments) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".obj");
  std::ofstream out(path);
  out.precision(17);
  const double pi = std::numbers::pi;
  out << "v 0 0 1\n";
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      out << "v " << std::sin(theta) * std::cos(phi) << " " << std::sin(theta) * std::sin(phi)
          << " " << std::cos(theta) << "\n";
    }
  }
  out << "v 0 0 -1\n";
  auto ring = [&](int i, int j) { return 2 + (i - 1) * segments + (j % segments); };
  const int south = 2 + (rings - 1) * segments;
  for (int j = 0; j < segments; ++j) out << "f 1 " << ring(1, j) << " " << ring(1, j + 1) << "\n";
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      out << "f " << ring(i, j) << " " << ring(i + 1, j) << " " << ring(i + 1, j + 1) << "\n";
      out << "f " << ring(i, j) << " " << ring(i + 1, j + 1) << " " << ring(i, j + 1) << "\n";
    }
  }
  for (int j = 0; j < segments; ++j)
    out << "f " << ring(rings - 1, j) << " " << south << " " << ring(rings - 1, j + 1) << "\n";
  return path;
}

}  // namespace dk::test
