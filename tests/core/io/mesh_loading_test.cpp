#include "core/io/mesh_loading.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/mesh/mesh_repair.h"
#include "core/util/errors.h"
#include "tests/core/io/mesh_file_fixture.h"

namespace dk {
namespace {

namespace fs = std::filesystem;
using test::dataPath;
using test::MeshLoadingFileTest;
using test::readBytes;

Eigen::AlignedBox3d boundingBox(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (int i = 0; i < mesh.vertexCount(); ++i) box.extend(mesh.vertices.row(i).transpose());
  return box;
}

// ---------------------------------------------------------------------------------------------
// Every test mesh loads with the welded counts of the mesh index (INDEX.md).

struct IndexedMesh {
  const char* file;
  int vertices;
  int triangles;
};

void PrintTo(const IndexedMesh& m, std::ostream* os) { *os << m.file; }

class MeshLoadingIndexTest : public ::testing::TestWithParam<IndexedMesh> {};

TEST_P(MeshLoadingIndexTest, LoadsWithTheIndexedCounts) {
  const IndexedMesh& expected = GetParam();
  const LoadedMesh loaded = loadMesh(dataPath(expected.file));
  EXPECT_EQ(loaded.mesh.vertexCount(), expected.vertices);
  EXPECT_EQ(loaded.mesh.triangleCount(), expected.triangles);
  EXPECT_EQ(loaded.report.format, fs::path(expected.file).extension().string().substr(1));
  EXPECT_GE(loaded.report.file_vertices, expected.vertices);
  EXPECT_EQ(loaded.report.meshes_merged, 1);
  EXPECT_FALSE(loaded.report.notes.empty());

  // The result is clean: every vertex is used, no face repeats an index.
  ASSERT_GT(loaded.mesh.triangleCount(), 0);
  std::vector<char> used(loaded.mesh.vertexCount(), 0);
  for (int f = 0; f < loaded.mesh.triangleCount(); ++f) {
    const Eigen::RowVector3i t = loaded.mesh.triangles.row(f);
    ASSERT_TRUE((t.array() >= 0).all() && (t.array() < loaded.mesh.vertexCount()).all());
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) << "face " << f;
    for (int k = 0; k < 3; ++k) used[t[k]] = 1;
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
  EXPECT_TRUE(loaded.mesh.vertices.allFinite());
}

INSTANTIATE_TEST_SUITE_P(
    MeshLoadingData, MeshLoadingIndexTest,
    ::testing::Values(
        IndexedMesh{"box_25mm.stl", 8, 12}, IndexedMesh{"pyramid_25mm.stl", 5, 6},
        IndexedMesh{"l_corner.off", 16, 28}, IndexedMesh{"dodecahedron.off", 20, 36},
        IndexedMesh{"ellipsoid.off", 162, 320}, IndexedMesh{"cylinder_28mm.stl", 722, 1440},
        IndexedMesh{"spool.off", 649, 1294}, IndexedMesh{"bunny_npm.obj", 1839, 3674},
        IndexedMesh{"duck.obj", 2108, 4212}, IndexedMesh{"dino.off", 3916, 7828},
        IndexedMesh{"ycb_006_mustard_bottle.obj", 7866, 15728},
        IndexedMesh{"ycb_004_sugar_box.obj", 8194, 16384},
        IndexedMesh{"ycb_011_banana.obj", 7866, 15728}, IndexedMesh{"koala_toy.obj", 3560, 7116},
        IndexedMesh{"torus.stl", 1536, 3072}, IndexedMesh{"stanford_bunny_open.obj", 34834, 69451},
        IndexedMesh{"teapot_npm.obj", 529, 992},
        IndexedMesh{"blobby_shuffled_orientation.off", 2027, 4050},
        IndexedMesh{"toy_wedge_block_dupface.obj", 26, 48}),
    [](const ::testing::TestParamInfo<IndexedMesh>& param_info) {
      std::string name = param_info.param.file;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

TEST(MeshLoadingTest, SamplesLoad) {
  for (const char* name :
       {"duck.obj", "bunny_npm.obj", "ycb_006_mustard_bottle.obj", "toy_wedge_block_dupface.obj"}) {
    const LoadedMesh loaded = loadMesh(std::string(DKGRASP_SAMPLES) + "/" + name);
    EXPECT_GT(loaded.mesh.triangleCount(), 0) << name;
  }
}

TEST(MeshLoadingTest, BinaryStlIsWeldedAndKeepsItsUnits) {
  const LoadedMesh loaded = loadMesh(dataPath("box_25mm.stl"));
  EXPECT_EQ(loaded.report.format, "stl");
  EXPECT_EQ(loaded.report.file_vertices, 36);
  EXPECT_EQ(loaded.report.file_faces, 12);
  EXPECT_EQ(loaded.report.vertices_welded, 28);
  EXPECT_EQ(loaded.report.polygons_triangulated, 0);
  EXPECT_TRUE(loaded.report.warnings.empty());
  EXPECT_TRUE(boundingBox(loaded.mesh).sizes().isApprox(Eigen::Vector3d(25, 25, 25), 1e-6));
}

TEST(MeshLoadingTest, TorusKeepsItsMillimetres) {
  const LoadedMesh loaded = loadMesh(dataPath("torus.stl"));
  const Eigen::Vector3d size = boundingBox(loaded.mesh).sizes();
  EXPECT_NEAR(size.x(), 28.54, 0.01);
  EXPECT_NEAR(size.y(), 28.54, 0.01);
  EXPECT_NEAR(size.z(), 5.66, 0.01);
}

TEST(MeshLoadingTest, OffPolygonsAreTriangulated) {
  const LoadedMesh loaded = loadMesh(dataPath("dodecahedron.off"));
  EXPECT_EQ(loaded.report.file_vertices, 20);
  EXPECT_EQ(loaded.report.file_faces, 12);
  EXPECT_EQ(loaded.report.polygons_triangulated, 12);
  EXPECT_EQ(loaded.mesh.triangleCount(), 36);
}

TEST(MeshLoadingTest, ObjWithMissingMaterialLoadsSilently) {
  // The OBJ names a material library that is not shipped beside it.
  const std::string path = dataPath("ycb_006_mustard_bottle.obj");
  ASSERT_NE(readBytes(path).find("mtllib textured_simple_reoriented.mtl"), std::string::npos);
  ASSERT_FALSE(fs::exists(dataPath("textured_simple_reoriented.mtl")));
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const LoadedMesh loaded = loadMesh(path);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(loaded.mesh.vertexCount(), 7866);
  EXPECT_EQ(loaded.mesh.triangleCount(), 15728);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(MeshLoadingTest, WedgeReportsItsFin) {
  // Faces 18 and 20 of the file are one triangle wound both ways: both copies go.
  const LoadedMesh loaded = loadMesh(dataPath("toy_wedge_block_dupface.obj"));
  EXPECT_EQ(loaded.report.duplicate_faces_dropped, 2);
  EXPECT_EQ(loaded.report.fin_faces_dropped, 2);
  EXPECT_EQ(loaded.report.degenerate_faces_dropped, 0);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0],
            "dropped 2 faces present with both windings (a zero-thickness fin or the wall "
            "between touching solids)");
  EXPECT_EQ(loaded.report.notes.back(), "result: 26 vertices, 48 triangles");
}

TEST(MeshLoadingTest, ReadMeshFileMergesOnlyIdenticalStlCorners) {
  // A binary STL gives three corners a facet; copies at identical positions are merged while
  // reading and counted as welded, nothing else is cleaned.
  const LoadedMesh raw = readMeshFile(dataPath("box_25mm.stl"));
  EXPECT_EQ(raw.report.file_vertices, 36);
  EXPECT_EQ(raw.mesh.vertexCount(), 8);
  EXPECT_EQ(raw.report.vertices_welded, 28);
  EXPECT_EQ(raw.mesh.triangleCount(), 12);
  ASSERT_EQ(raw.report.notes.size(), 1u);
  EXPECT_EQ(raw.report.notes[0], "read 36 vertices and 12 faces (stl)");
  EXPECT_EQ(loadMesh(dataPath("box_25mm.stl")).report.vertices_welded, 28);
}

TEST(MeshLoadingTest, ReadMeshFileLeavesUnusedAndDegenerateElements) {
  const std::string path = ::testing::TempDir() + "/dkgrasp_read_raw.off";
  // A tetrahedron, an unused vertex (9 9 9) and a face on three collinear points.
  std::ofstream(path) << "OFF\n6 5 0\n0 0 0\n1 0 0\n0 1 0\n9 9 9\n2 0 0\n0 0 1\n"
                         "3 0 2 1\n3 0 1 5\n3 0 5 2\n3 1 2 5\n3 0 1 4\n";
  const LoadedMesh raw = readMeshFile(path);
  const LoadedMesh loaded = loadMesh(path);
  fs::remove(path);
  EXPECT_EQ(raw.mesh.vertexCount(), 6);
  EXPECT_EQ(raw.mesh.triangleCount(), 5);
  EXPECT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
  EXPECT_EQ(loaded.report.degenerate_faces_dropped, 1);
}

TEST(MeshLoadingTest, LoadMeshIsReadMeshFileThenCleanMesh) {
  LoadedMesh raw = readMeshFile(dataPath("stanford_bunny_open.obj"));
  const CleanReport clean = cleanMesh(raw.mesh, LoadOptions{}.weld_tolerance);
  const LoadedMesh loaded = loadMesh(dataPath("stanford_bunny_open.obj"));
  EXPECT_EQ(raw.mesh.vertices, loaded.mesh.vertices);
  EXPECT_EQ(raw.mesh.triangles, loaded.mesh.triangles);
  EXPECT_EQ(clean.vertices_welded, loaded.report.vertices_welded);
}

TEST(MeshLoadingTest, SameWindingDuplicateKeepsItsFirstCopy) {
  const std::string path = ::testing::TempDir() + "/dkgrasp_same_winding_duplicate.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 3 4 2\n";
  const LoadedMesh loaded = loadMesh(path);
  fs::remove(path);
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
  EXPECT_EQ(loaded.report.duplicate_faces_dropped, 1);
  EXPECT_EQ(loaded.report.fin_faces_dropped, 0);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0], "dropped 1 duplicate face");
}

TEST(MeshLoadingTest, IsDeterministic) {
  const LoadedMesh a = loadMesh(dataPath("teapot_npm.obj"));
  const LoadedMesh b = loadMesh(dataPath("teapot_npm.obj"));
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}

TEST(MeshLoadingTest, RejectsInvalidOptions) {
  LoadOptions options;
  options.weld_tolerance = -1.0;
  EXPECT_THROW(loadMesh(dataPath("box_25mm.stl"), options), OptionError);
  options = LoadOptions{};
  options.max_triangles = 0;
  EXPECT_THROW(loadMesh(dataPath("box_25mm.stl"), options), OptionError);
}

TEST(MeshLoadingTest, HonoursMaxTrianglesAtTheLimit) {
  LoadOptions options;
  options.max_triangles = 12;
  EXPECT_EQ(loadMesh(dataPath("box_25mm.stl"), options).mesh.triangleCount(), 12);
}

// ---------------------------------------------------------------------------------------------
// Small files written at test time: edge cases and every kind of bad input.

const char* const kTetrahedronObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST_F(MeshLoadingFileTest, MissingFile) {
  expectInputError((dir_ / "missing.obj").string(), "file not found");
}

TEST_F(MeshLoadingFileTest, Directory) {
  fs::create_directory(dir_ / "folder.obj");
  expectInputError((dir_ / "folder.obj").string(), "is a directory");
}

// Root reads a mode-000 file anyway, so as root the file is loaded with the effective user
// nobody; the real and saved user stay root, so seteuid(0) takes the privileges back.
TEST_F(MeshLoadingFileTest, NoPermission) {
  const std::string path = write("locked.obj", kTetrahedronObj);
  fs::permissions(path, fs::perms::none);
  const bool root = ::geteuid() == 0;
  constexpr uid_t kNobody = 65534;
  if (root) {
    ASSERT_EQ(::seteuid(kNobody), 0) << std::strerror(errno);
  }
  expectInputError(path, "cannot be opened for reading: permission denied");
  if (root) {
    ASSERT_EQ(::seteuid(0), 0) << std::strerror(errno);
  }
}

TEST_F(MeshLoadingFileTest, EmptyFile) {
  expectInputError(write("empty.stl", ""), "empty file");
  expectInputError(write("empty.obj", ""), "empty file");
}

TEST_F(MeshLoadingFileTest, TextThatIsNotAMesh) {
  const std::string text = "Dear reader,\nthis is a letter, not a mesh.\n";
  expectInputError(write("letter.txt", text), "cannot be read as a mesh");
  expectInputError(write("letter.obj", text), "not an OBJ file: no vertex or face statements");
  expectInputError(write("letter.stl", text), "not an STL file");
  expectInputError(write("letter.off", text), "not an OFF file");
  expectInputError(write("letter.ply", text), "not a PLY file");
  expectInputError(write("letter2.obj", "# a comment\n" + text),
                   "not an OBJ file: no vertex or face");
}

TEST_F(MeshLoadingFileTest, BinaryGarbage) {
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i)
    garbage[i] = static_cast<char>(i * 2654435761u >> 13);
  for (const char* name : {"garbage.stl", "garbage.obj", "garbage.off", "garbage.ply"}) {
    expectInputError(write(name, garbage), "");
  }
}

TEST_F(MeshLoadingFileTest, TruncatedBinaryStl) {
  // Cut in the middle of the sixth facet.
  std::string bytes = readBytes(dataPath("box_25mm.stl"));
  bytes.resize(84 + 50 * 5 + 17);
  expectInputError(write("truncated.stl", bytes),
                   "binary STL header claims 12 triangles but the file holds 5");
}

TEST_F(MeshLoadingFileTest, BinaryStlShorterThanItsHeader) {
  expectInputError(write("stub.stl", std::string(50, '\0')), "shorter than the 84-byte header");
}

TEST_F(MeshLoadingFileTest, BinaryStlWhoseHeaderClaimsTooManyTriangles) {
  expectInputError(writeStl("lying.stl", 100, 12), "claims 100 triangles but the file holds 12");
}

TEST_F(MeshLoadingFileTest, BinaryStlCountThatOverflows32Bits) {
  // 84 + 50 * 2147483660 wraps to the true file size in 32-bit arithmetic.
  const std::uint32_t count = 2147483660u;
  ASSERT_EQ(static_cast<std::uint32_t>(84u + 50u * count), 84u + 50u * 12u);
  expectInputError(writeStl("overflow.stl", count, 12), "claims 2147483660 triangles");
}

TEST_F(MeshLoadingFileTest, BinaryStlWithSolidHeaderAndLyingCount) {
  // assimp would read this as an empty ASCII STL.
  expectInputError(writeStl("solid.stl", 100, 12, "solid box exported by some tool"),
                   "claims 100 triangles");
}

TEST_F(MeshLoadingFileTest, BinaryStlWithSolidHeaderAndTrueCountIsBinary) {
  const LoadedMesh loaded = loadMesh(writeStl("solid.stl", 12, 12, "solid box"));
  EXPECT_EQ(loaded.mesh.triangleCount(), 12);
}

TEST_F(MeshLoadingFileTest, BinaryStlWithoutTriangles) {
  expectInputError(writeStl("none.stl", 0, 0), "no triangles");
}

TEST_F(MeshLoadingFileTest, AsciiStlSolidsAreMerged) {
  auto solid = [](const std::string& name, const std::string& z) {
    return "solid " + name + "\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 " + z +
           "\n  vertex 1 0 " + z + "\n  vertex 0 1 " + z + "\n endloop\nendfacet\nendsolid " +
           name + "\n";
  };
  const LoadedMesh loaded = loadMesh(write("two.stl", solid("first", "0") + solid("second", "1")));
  EXPECT_EQ(loaded.report.meshes_merged, 2);
  EXPECT_EQ(loaded.mesh.triangleCount(), 2);
  EXPECT_EQ(loaded.mesh.vertexCount(), 6);
}

TEST_F(MeshLoadingFileTest, NanCoordinate) {
  expectInputError(write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
                   "NaN or Inf vertex coordinate (vertex");
}

TEST_F(MeshLoadingFileTest, InfCoordinate) {
  expectInputError(write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n"),
                   "NaN or Inf vertex coordinate (vertex 2)");
}

TEST_F(MeshLoadingFileTest, NanInAnUnusedVertexIsOnlyAWarning) {
  const LoadedMesh loaded = loadMesh(write("unused.off",
                                           "OFF\n5 4 0\n0 0 0\n1 0 0\nnan 0 0\n0 1 0\n0 0 1\n"
                                           "3 0 3 1\n3 0 1 4\n3 0 4 3\n3 1 3 4\n"));
  EXPECT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.report.unused_vertices_removed, 1);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_NE(loaded.report.warnings[0].find("NaN or Inf"), std::string::npos);
}

TEST_F(MeshLoadingFileTest, ZeroExtent) {
  expectInputError(write("point.obj", "v 1 2 3\nv 1 2 3\nv 1 2 3\nf 1 2 3\n"), "zero extent");
}

TEST_F(MeshLoadingFileTest, OnlyDegenerateTriangles) {
  expectInputError(write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"),
                   "no triangles left after cleaning");
}

TEST_F(MeshLoadingFileTest, OnlyPointsAndLines) {
  expectInputError(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n"), "");
}

TEST_F(MeshLoadingFileTest, PointsAndLinesAreDropped) {
  const LoadedMesh loaded = loadMesh(write("mixed.obj", std::string(kTetrahedronObj) + "l 1 2\n"));
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0], "dropped 1 point or line");
}

TEST_F(MeshLoadingFileTest, MaxTrianglesExceeded) {
  LoadOptions options;
  options.max_triangles = 11;
  expectInputError(dataPath("box_25mm.stl"), "too many triangles: 12 (limit 11)", options);
  options.max_triangles = 100;
  expectInputError(dataPath("bunny_npm.obj"), "too many triangles: 3674 (limit 100)", options);
  // Counted after triangulation: 12 pentagons make 36 triangles.
  options.max_triangles = 35;
  expectInputError(dataPath("dodecahedron.off"), "too many triangles: 36 (limit 35)", options);
}

TEST_F(MeshLoadingFileTest, OffCommentsInsideTheFaceListKeepEveryFace) {
  // assimp's own OFF reader takes the comment lines for faces and loses the last two.
  const LoadedMesh loaded =
      loadMesh(write("commented.off",
                     "# a comment before the header\nOFF\n4 4 6\n# vertices\n0 0 0\n1 0 0\n0 1 0\n"
                     "0 0 1\n\n# faces\n# ------\n3 0 2 1\n3 0 1 3   # trailing comment\n"
                     "3 0 3 2\n3 1 2 3\n"));
  EXPECT_EQ(loaded.report.file_faces, 4);
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
}

TEST_F(MeshLoadingFileTest, OffWithCountsOnTheKeywordLineAndColours) {
  const LoadedMesh loaded =
      loadMesh(write("coloured.off",
                     "COFF 4 4 6\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                     "0 0 1 9 9 9 255\n3 0 2 1 1 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  EXPECT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
}

TEST_F(MeshLoadingFileTest, OffKeepsUnusedVerticesUntilCleaning) {
  const LoadedMesh loaded = loadMesh(write("unused.off",
                                           "OFF\n5 4 0\n0 0 0\n1 0 0\n5 5 5\n0 1 0\n0 0 1\n"
                                           "3 0 3 1\n3 0 1 4\n3 0 4 3\n3 1 3 4\n"));
  EXPECT_EQ(loaded.report.file_vertices, 5);
  EXPECT_EQ(loaded.report.unused_vertices_removed, 1);
  EXPECT_EQ(loaded.mesh.vertexCount(), 4);
}

TEST_F(MeshLoadingFileTest, OffHeaderClaimsMoreFacesThanTheFileHolds) {
  expectInputError(write("short.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n"),
                   "OFF header claims 4 vertices and 4 faces but the file holds 5 data lines");
}

TEST_F(MeshLoadingFileTest, OffIndexOutOfRange) {
  expectInputError(write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                   "out-of-range vertex index");
}

// ---------------------------------------------------------------------------------------------
// The OBJ reader (not assimp's: see core/io/obj_reader.h).

TEST_F(MeshLoadingFileTest, ObjKeepsItsOwnVertexList) {
  const LoadedMesh loaded = loadMesh(write("tet.obj", kTetrahedronObj));
  EXPECT_EQ(loaded.report.file_vertices, 4);  // not one per face corner
  EXPECT_EQ(loaded.report.file_faces, 4);
  EXPECT_EQ(loaded.report.vertices_welded, 0);
  EXPECT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.mesh.triangles.row(0), Eigen::RowVector3i(0, 2, 1));
  EXPECT_TRUE(loaded.report.warnings.empty());
}

TEST_F(MeshLoadingFileTest, ObjCornerFormsNegativeIndicesCrlfAndBom) {
  const LoadedMesh loaded = loadMesh(write(
      "forms.obj",
      "\xEF\xBB\xBFo tet\r\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 0 0 1\r\nvt 0 0\r\nvn 0 0 1\r\n"
      "g side\r\nusemtl none\r\ns off\r\nf 1/1 3/1 2/1\r\nf 1//1 2//1 4//1\r\n"
      "f 1/1/1 4/1/1 3/1/1\r\nf -3 -2 -1"));  // no final line break
  EXPECT_EQ(loaded.mesh.triangleCount(), 4);
  EXPECT_EQ(loaded.mesh.triangles.row(3), Eigen::RowVector3i(1, 2, 3));
  EXPECT_TRUE(loaded.report.warnings.empty());
}

TEST_F(MeshLoadingFileTest, ObjForwardReferencesAreResolvedAtTheEnd) {
  const LoadedMesh loaded =
      readMeshFile(write("forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  EXPECT_EQ(loaded.mesh.triangleCount(), 1);
}

TEST_F(MeshLoadingFileTest, ObjIndexErrorsNameTheLine) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expectInputError(write("range.obj", v + "f 1 2 3\nf 1 2 9\n"),
                   "line 5: vertex index 9 out of range (the file has 3 vertices)");
  expectInputError(write("negative.obj", v + "f -1 -2 -4\n"),
                   "line 4: relative vertex index -4 reaches before the first vertex (3 vertices");
  expectInputError(write("zero.obj", v + "f 0 1 2\n"), "line 4: vertex index 0");
  expectInputError(write("word.obj", v + "f 1 2 x/1\n"), "line 4: bad vertex index 'x/1'");
  expectInputError(write("short.obj", "v 0 0\n"), "line 1: a vertex needs three numeric");
}

TEST_F(MeshLoadingFileTest, ObjBinaryDataIsRefused) {
  expectInputError(write("nul.obj", std::string("v 0 0 0\nv 1\0 0 0\n", 18)),
                   "not an OBJ file: binary data (byte 11)");
}

TEST_F(MeshLoadingFileTest, ObjUnknownStatementsAreAWarning) {
  const LoadedMesh loaded =
      loadMesh(write("chatty.obj", std::string(kTetrahedronObj) + "hello there\nbye\n"));
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_EQ(loaded.report.warnings[0],
            "ignored 2 unrecognised lines (the first, line 9, begins with 'hello')");
}

TEST_F(MeshLoadingFileTest, ObjConcaveQuadIsSplitAtItsReflexCorner) {
  // An arrowhead: corner 3 (0.3, 0.3) is reflex, so only the diagonal 1-3 stays inside.
  const LoadedMesh loaded =
      readMeshFile(write("arrow.obj", "v 0 0 0\nv 1 0 0\nv 0.3 0.3 0\nv 0 1 0\nf 1 2 3 4\n"));
  ASSERT_EQ(loaded.mesh.triangleCount(), 2);
  EXPECT_EQ(loaded.report.polygons_triangulated, 1);
  double area = 0.0;
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d a = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 2)).transpose();
    area += 0.5 * (b - a).cross(c - a).z();  // signed: a triangle outside would subtract
    EXPECT_GT((b - a).cross(c - a).z(), 0.0) << "triangle " << f << " is wound backwards";
  }
  EXPECT_NEAR(area, 0.3, 1e-12);
}

TEST_F(MeshLoadingFileTest, ObjConcavePolygonIsEarClippedInFileOrder) {
  // An L-shaped hexagon between two triangles: 4 triangles in the middle, in place.
  const LoadedMesh loaded =
      loadMesh(write("ell.obj",
                     "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 -1\nv 2 0 -1\n"
                     "f 1 8 2\nf 1 2 3 4 5 6\nf 1 7 8\n"));
  ASSERT_EQ(loaded.mesh.triangleCount(), 6);
  EXPECT_EQ(loaded.mesh.triangles.row(0), Eigen::RowVector3i(0, 7, 1));
  EXPECT_EQ(loaded.mesh.triangles.row(5), Eigen::RowVector3i(0, 6, 7));
  double area = 0.0;
  for (int f = 1; f < 5; ++f) {
    const Eigen::Vector3d a = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 2)).transpose();
    EXPECT_GT((b - a).cross(c - a).z(), 0.0) << "triangle " << f;
    area += 0.5 * (b - a).cross(c - a).z();
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
  EXPECT_TRUE(loaded.report.warnings.empty());
}

TEST_F(MeshLoadingFileTest, ObjOverTheTriangleLimitIsCountedNotStored) {
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 1000; ++i) obj += "f 1 2 3\n";
  LoadOptions options;
  options.max_triangles = 10;
  expectInputError(write("many.obj", obj), "too many triangles: 1000 (limit 10)", options);
}

// The vertex list is bounded by the triangle limit too (3 per triangle): beyond it vertices are
// counted, not stored, so that a file of vertices alone cannot exhaust memory.
TEST_F(MeshLoadingFileTest, ObjOverTheVertexLimitIsCountedNotStored) {
  std::string obj;
  for (int i = 0; i < 1000; ++i)
    obj += "v " + std::to_string(i) + " " + std::to_string(i * i) + " 0\n";
  obj += "f 1 2 3\n";
  LoadOptions options;
  options.max_triangles = 10;
  expectInputError(write("cloud.obj", obj), "too many vertices: 1000 (limit 30,", options);
  options.max_triangles = 334;  // 1002 vertices allowed
  EXPECT_EQ(readMeshFile(write("cloud.obj", obj), options).mesh.triangleCount(), 1);
}

// OFF counts are checked against the limits before any data line is read.
TEST_F(MeshLoadingFileTest, OffHeaderOverTheLimitsIsRefusedBeforeTheData) {
  LoadOptions options;
  options.max_triangles = 10;
  expectInputError(write("many_faces.off", "OFF\n4 11 0\n"), "too many faces: 11 faces", options);
  expectInputError(write("many_vertices.off", "OFF\n31 1 0\n"), "too many vertices: 31 (limit 30,",
                   options);
}

// Trailing lines after the last face are never looked at (nor stored).
TEST_F(MeshLoadingFileTest, OffLinesAfterTheLastFaceAreIgnored) {
  std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (int i = 0; i < 1000; ++i) off += "junk that is no face\n";
  EXPECT_EQ(loadMesh(write("junk.off", off)).mesh.triangleCount(), 4);
}

// An ASCII STL's facets are counted before assimp parses (and holds) them. A "vertex" keyword
// is placed across the counter's 1 MiB read boundary: the count must still be exact.
// Facets beyond the limit are counted, not stored; the file is read in chunks, and a word may
// straddle two.
TEST_F(MeshLoadingFileTest, AsciiStlOverTheTriangleLimitIsCountedNotStored) {
  constexpr std::size_t kBoundary = std::size_t{1} << 20;
  constexpr int kFacets = 12000;
  std::string stl = "solid strip\n";
  for (int i = 0; i < kFacets; ++i) {
    const std::string x0 = std::to_string(i), x1 = std::to_string(i + 1);
    stl += "facet normal 0 0 1\nouter loop\n";
    for (const std::string& corner : {x0 + " 0 0", x1 + " 0 0", x0 + " 1 0"}) {
      if (stl.size() + 3 <= kBoundary && stl.size() + 128 > kBoundary)
        stl.append(kBoundary - 3 - stl.size(), ' ');  // "vertex" starts 3 bytes before it
      stl += "vertex " + corner + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid strip\n";
  ASSERT_GT(stl.size(), kBoundary);
  ASSERT_EQ(stl.compare(kBoundary - 3, 6, "vertex"), 0);
  LoadOptions options;
  options.max_triangles = kFacets - 1;
  const std::string path = write("strip.stl", stl);
  expectInputError(path, "too many triangles: 12000 (limit 11999)", options);
  options.max_triangles = kFacets;
  const LoadedMesh loaded = readMeshFile(path, options);
  EXPECT_EQ(loaded.mesh.triangleCount(), kFacets);
  EXPECT_EQ(boundingBox(loaded.mesh).max(), Eigen::Vector3d(kFacets, 1, 0));
  EXPECT_EQ(loaded.mesh.vertexCount(), 2 * kFacets + 1);  // corners shared along the strip
}

TEST_F(MeshLoadingFileTest, ObjExtentOutOfRange) {
  expectInputError(write("vast.obj", "v 1e300 0 0\nv 0 1e300 0\nv 0 0 1e300\nf 1 2 3\n"),
                   "extent out of range: the bounding-box diagonal is 1.73e+300");
}

TEST_F(MeshLoadingFileTest, ObjOnlyPointsAndLinesSaySo) {
  expectInputError(write("wire.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\nf 1 2\n"),
                   "no triangles in the file (only points and lines)");
}

// ---------------------------------------------------------------------------------------------
// PLY files are checked against their header before assimp reads them.

std::string plyHeader(const std::string& format, int vertices, int faces) {
  return "ply\nformat " + format + " 1.0\ncomment test\nelement vertex " +
         std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

const char* const kTetrahedronPlyData =
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string binaryTetrahedronPly(int vertices, int faces) {
  std::string bytes = plyHeader("binary_little_endian", vertices, faces);
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::int32_t t[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  bytes.append(reinterpret_cast<const char*>(p), sizeof p);
  for (const auto& face : t) {
    bytes += '\3';
    bytes.append(reinterpret_cast<const char*>(face), sizeof face);
  }
  return bytes;
}

TEST_F(MeshLoadingFileTest, PlyAsciiAndBinaryLoad) {
  EXPECT_EQ(
      loadMesh(write("a.ply", plyHeader("ascii", 4, 4) + kTetrahedronPlyData)).mesh.triangleCount(),
      4);
  EXPECT_EQ(loadMesh(write("b.ply", binaryTetrahedronPly(4, 4))).mesh.triangleCount(), 4);
}

TEST_F(MeshLoadingFileTest, PlyCountsThatLieAreRefused) {
  expectInputError(write("more_vertices.ply", plyHeader("ascii", 100, 4) + kTetrahedronPlyData),
                   "line 15: vertex 4 has 4 values, expected 3 (PLY header claims 100 vertices)");
  expectInputError(write("more_faces.ply", plyHeader("ascii", 4, 40) + kTetrahedronPlyData),
                   "PLY header claims 40 faces but the file ends after 4");
  expectInputError(write("fewer_faces.ply", plyHeader("ascii", 4, 3) + kTetrahedronPlyData),
                   "line 18: data after the last element");
  expectInputError(write("bin_more_faces.ply", binaryTetrahedronPly(4, 5)),
                   "truncated binary PLY: PLY header claims 5 faces but the file ends in face 4");
  expectInputError(write("bin_fewer_faces.ply", binaryTetrahedronPly(4, 3)),
                   "binary PLY has 13 bytes after its last element");
  expectInputError(write("bin_more_vertices.ply", binaryTetrahedronPly(5, 4)),
                   "(a wrong count in the header misaligns the data)");
}

TEST_F(MeshLoadingFileTest, PlyFaceIndexOutOfRange) {
  expectInputError(
      write("range.ply", plyHeader("ascii", 4, 1) + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 7\n"),
      "line 15: face 0 refers to vertex '7' of 4");
}

TEST_F(MeshLoadingFileTest, PlyTriangleLimit) {
  LoadOptions options;
  options.max_triangles = 3;
  expectInputError(write("t.ply", binaryTetrahedronPly(4, 4)), "too many triangles: 4 (limit 3)",
                   options);
}

TEST_F(MeshLoadingFileTest, SceneGraphTransformsAreApplied) {
  // One tetrahedron placed twice: translated, and mirrored (x -> -2x) with scale 2.
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="tet" name="tet"><mesh>
    <source id="pos">
      <float_array id="pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
      <technique_common><accessor source="#pos-array" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common>
    </source>
    <vertices id="vtx"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="a" name="a"><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
      <instance_geometry url="#tet"/></node>
    <node id="b" name="b"><matrix>-2 0 0 -10 0 2 0 0 0 0 2 0 0 0 0 1</matrix>
      <instance_geometry url="#tet"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  const LoadedMesh loaded = loadMesh(write("two.dae", dae));
  EXPECT_EQ(loaded.report.format, "dae");
  EXPECT_EQ(loaded.report.meshes_merged, 2);
  ASSERT_EQ(loaded.mesh.vertexCount(), 8);
  ASSERT_EQ(loaded.mesh.triangleCount(), 8);
  const Eigen::AlignedBox3d box = boundingBox(loaded.mesh);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(-12, 0, 0)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(11, 2, 2)));
  // Both instances stay outward: the mirrored one has its winding turned back.
  double volume = 0.0;
  for (int f = 0; f < loaded.mesh.triangleCount(); ++f) {
    const Eigen::Vector3d a = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = loaded.mesh.vertices.row(loaded.mesh.triangles(f, 2)).transpose();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  EXPECT_NEAR(volume, 1.0 / 6.0 + 8.0 / 6.0, 1e-9);
}

}  // namespace
}  // namespace dk
