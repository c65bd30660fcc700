// STL: binary against ASCII, what may follow a binary STL's last facet, and the ASCII reader's
// grammar (tests/data/bad/README.md, "STL: what is read, what is refused").
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/mesh_loading.h"
#include "tests/core/io/mesh_file_fixture.h"

namespace dk {
namespace {

using test::dataPath;
using test::readBytes;

class StlReadingTest : public test::MeshLoadingFileTest {};

// ASCII STL, 7 lines a facet after the solid line (facet k starts on line 2 + 7 k).
std::string asciiFacet(const std::vector<std::array<double, 3>>& corners) {
  std::string text = "  facet normal 0 0 0\n    outer loop\n";
  for (const auto& c : corners) {
    char line[128];
    std::snprintf(line, sizeof line, "      vertex %.17g %.17g %.17g\n", c[0], c[1], c[2]);
    text += line;
  }
  return text + "    endloop\n  endfacet\n";
}

const std::vector<std::vector<std::array<double, 3>>> kTetrahedron = {
    {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
    {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

std::string asciiTetrahedron(int extra_vertex_facet = -1) {
  std::string text = "solid tet\n";
  for (int k = 0; k < 4; ++k) {
    auto corners = kTetrahedron[k];
    if (k == extra_vertex_facet) corners.push_back({1, 1, 1});
    text += asciiFacet(corners);
  }
  return text + "endsolid tet\n";
}

// --- what follows a binary STL's last facet -------------------------------------------------

TEST_F(StlReadingTest, FewerBytesThanAFacetAfterTheLastOneAreIgnoredWithAWarning) {
  const std::string box = readBytes(dataPath("box_25mm.stl"));
  const LoadedMesh loaded = loadMesh(write("tail49.stl", box + std::string(49, 'x')));
  EXPECT_EQ(loaded.mesh.triangleCount(), 12);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0], "binary STL has 49 bytes after its last triangle (ignored)");
  // One facet's worth is no longer padding.
  expectInputError(write("tail50.stl", box + std::string(50, 'x')),
                   "not an STL file: its binary header claims 12 triangles (684 bytes) but 50 "
                   "more bytes follow (only zeros, or fewer than 50 bytes, may)");
}

TEST_F(StlReadingTest, ZeroPaddingIsIgnoredWithAWarningUpToOneMebibyte) {
  const std::string box = readBytes(dataPath("box_25mm.stl"));
  const LoadedMesh loaded = loadMesh(write("zeros.stl", box + std::string(1 << 20, '\0')));
  EXPECT_EQ(loaded.mesh.triangleCount(), 12);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0],
            "binary STL has 1048576 zero bytes after its last triangle (ignored)");
  expectInputError(write("more_zeros.stl", box + std::string((1 << 20) + 1, '\0')),
                   "but 1048577 more bytes follow");
}

TEST_F(StlReadingTest, OneNonZeroByteMakesThePaddingNoPadding) {
  std::string tail(300, '\0');
  tail[299] = 1;
  expectInputError(write("dirty.stl", readBytes(dataPath("box_25mm.stl")) + tail),
                   "claims 12 triangles (684 bytes) but 300 more bytes follow");
}

TEST_F(StlReadingTest, CountTooLowIsRefused) {
  // The header says 10: the two facets after them are no padding.
  expectInputError(writeStl("low.stl", 10, 12),
                   "its binary header claims 10 triangles (584 bytes) but 100 more bytes follow");
}

TEST_F(StlReadingTest, ExecutableRenamedStlIsRefused) {
  // As /bin/ls: an ELF header, and bytes 80-83 that read as a count of 64.
  std::string elf(20000, '\0');
  for (std::size_t i = 0; i < elf.size(); ++i) elf[i] = static_cast<char>(i * 2654435761u >> 11);
  elf[0] = '\x7f';
  elf.replace(1, 3, "ELF");
  const std::uint32_t count = 64;
  std::memcpy(elf.data() + 80, &count, sizeof count);
  expectInputError(write("ls.stl", elf),
                   "not an STL file: its binary header claims 64 triangles (3284 bytes) but "
                   "16716 more bytes follow");
}

// --- binary or ASCII --------------------------------------------------------------------------

TEST_F(StlReadingTest, SolidFileWithABinaryByteIsStillReadAsAscii) {
  // A NUL on line 4: the first 512 bytes are not text, but the second line starts a facet.
  std::string text = asciiTetrahedron();
  text.insert(text.find("vertex 0 0 0") + 8, 1, '\0');
  expectInputError(write("nul.stl", text),
                   "ASCII STL line 4: expected a vertex coordinate, found '0?'");
}

TEST_F(StlReadingTest, BinaryHeaderStartingWithSolidIsJudgedAsBinary) {
  expectInputError(writeStl("solid_low.stl", 10, 12, "solid exported by a tool"),
                   "its binary header claims 10 triangles");
}

TEST_F(StlReadingTest, AsciiReadsTheSameMeshAsBinary) {
  // The box's float coordinates written with 17 digits are the same doubles.
  const LoadedMesh binary = readMeshFile(dataPath("box_25mm.stl"));
  std::string text = "solid box\n";
  for (int f = 0; f < binary.mesh.triangleCount(); ++f) {
    std::vector<std::array<double, 3>> corners;
    for (int k = 0; k < 3; ++k) {
      const auto p = binary.mesh.vertices.row(binary.mesh.triangles(f, k));
      corners.push_back({p.x(), p.y(), p.z()});
    }
    text += asciiFacet(corners);
  }
  const LoadedMesh ascii = readMeshFile(write("box.stl", text + "endsolid box\n"));
  EXPECT_TRUE(ascii.mesh.vertices == binary.mesh.vertices);
  EXPECT_TRUE(ascii.mesh.triangles == binary.mesh.triangles);
  EXPECT_EQ(ascii.report.vertices_welded, binary.report.vertices_welded);  // corners merged
  EXPECT_EQ(ascii.report.file_faces, 12);
  EXPECT_TRUE(ascii.report.warnings.empty());
}

// --- the ASCII grammar ------------------------------------------------------------------------

TEST_F(StlReadingTest, AsciiFacetWithFourVerticesNamesTheFacetAndItsLine) {
  expectInputError(write("four.stl", asciiTetrahedron(1)),
                   "ASCII STL line 14: facet 1 (line 9) has a fourth vertex: STL facets are "
                   "triangles");
}

TEST_F(StlReadingTest, AsciiFacetWithTwoVertices) {
  const std::string text =
      "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
      "endfacet\nendsolid two\n";
  expectInputError(write("two.stl", text),
                   "ASCII STL line 6: facet 0 (line 2) has 2 vertices: STL facets are triangles");
}

TEST_F(StlReadingTest, AsciiParseErrorsNameTheLine) {
  std::string text = asciiTetrahedron();
  text.replace(text.find("outer loop", 40), 10, "outer lop");  // the second facet's, line 10
  expectInputError(write("lop.stl", text), "ASCII STL line 10: expected 'loop', found 'lop'");

  text = asciiTetrahedron();
  text.replace(text.find("endfacet"), 8, "endfacets");
  expectInputError(write("s.stl", text),
                   "ASCII STL line 8: expected 'endfacet', found 'endfacets'");

  text = asciiTetrahedron();
  text.replace(text.find("1 0"), 1, "1,5");
  expectInputError(write("comma.stl", text), "ASCII STL line 5: expected a vertex coordinate");

  expectInputError(write("junk.stl", asciiTetrahedron() + "thanks for printing\n"),
                   "ASCII STL line 31: expected 'solid', found 'thanks'");
  expectInputError(write("cut.stl", asciiTetrahedron().substr(0, 100)),
                   "found the end of the file");
}

TEST_F(StlReadingTest, AsciiKeywordsInAnyCaseAndAFacetWithoutNormal) {
  std::string text = asciiTetrahedron();
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  text.replace(text.find("FACET NORMAL 0 0 0"), 18, "Facet");
  const LoadedMesh upper = loadMesh(write("upper.stl", text));
  const LoadedMesh lower = loadMesh(write("lower.stl", asciiTetrahedron()));
  EXPECT_TRUE(upper.mesh.vertices == lower.mesh.vertices);
  EXPECT_TRUE(upper.mesh.triangles == lower.mesh.triangles);
  EXPECT_TRUE(upper.report.warnings.empty());
  EXPECT_TRUE(upper.topology.watertight);
}

TEST_F(StlReadingTest, AsciiWithoutEndsolidIsReadWithAWarning) {
  std::string text = asciiTetrahedron();
  text.resize(text.find("endsolid"));
  const LoadedMesh loaded = loadMesh(write("open_end.stl", text));
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0],
            "ASCII STL ends without 'endsolid' (line 29): truncated after a facet?");
}

TEST_F(StlReadingTest, AsciiSolidWithoutFacetsHasNoTriangles) {
  expectInputError(write("empty_solid.stl", "solid nothing\nendsolid nothing\n"),
                   "no triangles in the file");
}

}  // namespace
}  // namespace dk
