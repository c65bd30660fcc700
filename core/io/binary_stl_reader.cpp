#include "core/io/binary_stl_reader.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "core/mesh/first_occurrence_numbering.h"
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
  FirstOccurrenceNumbering<Corner, PositionHash<float>> numbering(16, PositionHash<float>{});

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
        mesh.triangles(f, k) = numbering.number(c);
      }
    }
  }
  const std::vector<Corner>& corners = numbering.keys();  // distinct, in order of first occurrence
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
