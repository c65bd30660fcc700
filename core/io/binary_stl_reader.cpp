#include "core/io/binary_stl_reader.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "core/util/errors.h"

namespace dk::mesh_io {

std::pair<TriangleMesh, SceneCounts> readBinaryStl(const std::string& path, std::uint32_t facets,
                                                   long& merged_corners) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(path, "cannot be opened for reading");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
  if (std::fseek(file, static_cast<long>(kBinaryStlHeader), SEEK_SET) != 0) {
    throw InputError(path, "read error");
  }
  using Corner = std::array<float, 3>;
  std::vector<Corner> corners;  // distinct, in order of first occurrence
  std::vector<int> slots(16, -1);
  std::size_t mask = slots.size() - 1;
  auto hashOf = [](const Corner& c) {
    std::uint64_t h = 0;
    for (const float x : c) {
      std::uint32_t bits;
      const float normal = x + 0.0f;  // -0 and +0 are one position
      std::memcpy(&bits, &normal, sizeof bits);
      h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 29;
    }
    return h;
  };
  auto insert = [&](const Corner& c) {
    std::size_t at = hashOf(c) & mask;
    for (; slots[at] >= 0; at = (at + 1) & mask) {
      const Corner& q = corners[slots[at]];
      if (q[0] == c[0] && q[1] == c[1] && q[2] == c[2]) return slots[at];
    }
    slots[at] = static_cast<int>(corners.size());
    corners.push_back(c);
    if (2 * corners.size() > slots.size()) {
      slots.assign(2 * slots.size(), -1);
      mask = slots.size() - 1;
      for (std::size_t k = 0; k < corners.size(); ++k) {
        std::size_t to = hashOf(corners[k]) & mask;
        while (slots[to] >= 0) to = (to + 1) & mask;
        slots[to] = static_cast<int>(k);
      }
    }
    return static_cast<int>(corners.size()) - 1;
  };

  TriangleMesh mesh;
  mesh.triangles.resize(facets, 3);
  std::vector<char> chunk(kBinaryStlFacet * 4096);
  for (std::uint32_t f = 0; f < facets;) {
    const std::size_t want = std::min<std::size_t>(4096, facets - f);
    if (std::fread(chunk.data(), kBinaryStlFacet, want, file) != want) {
      throw InputError(path, "read error: the file ended early");
    }
    for (std::size_t i = 0; i < want; ++i, ++f) {
      const char* facet = chunk.data() + kBinaryStlFacet * i + 12;  // after the normal
      for (int k = 0; k < 3; ++k) {
        Corner c;
        std::memcpy(c.data(), facet + 12 * k, sizeof c);
        mesh.triangles(f, k) = insert(c);
      }
    }
  }
  mesh.vertices.resize(static_cast<Eigen::Index>(corners.size()), 3);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    mesh.vertices.row(static_cast<Eigen::Index>(k)) << corners[k][0], corners[k][1], corners[k][2];
  }
  merged_corners = 3L * facets - static_cast<long>(corners.size());
  SceneCounts counts;
  counts.vertices = 3L * facets;
  counts.faces = facets;
  counts.triangles = facets;
  counts.meshes = 1;
  return {std::move(mesh), counts};
}

}  // namespace dk::mesh_io
