// Flat and nearly flat meshes are refused by loadMesh (thinner than 1e-4 of the bounding-box
// diagonal across their plane of least spread), not by readMeshFile.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

#include "core/io/mesh_loading.h"
#include "tests/core/io/mesh_file_fixture.h"

namespace dk {
namespace {

class MeshLoadingFlatTest : public test::MeshLoadingFileTest {
 protected:
  // A closed 1 x 1 x `thickness` box; tilted, no face is axis-aligned.
  std::string writeSlab(const std::string& name, double thickness, bool tilted = false) const {
    const Eigen::Matrix3d rotation =
        tilted ? Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix()
               : Eigen::Matrix3d::Identity();
    std::ostringstream obj;
    obj.precision(17);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p =
          rotation * Eigen::Vector3d((i & 1) ^ (i >> 1 & 1), i >> 1 & 1, thickness * (i >> 2));
      obj << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    // Corners 0-3 go round the bottom (0,0) (1,0) (1,1) (0,1), 4-7 the top.
    obj << "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
           "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    return write(name, obj.str());
  }
};

TEST_F(MeshLoadingFlatTest, SingleTriangleIsFlat) {
  expectInputError(write("one.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                   "flat: all vertices lie in a slab 0 thick, under 0.0001 of the bounding-box "
                   "diagonal (1.41); the grasp model needs a solid with volume, not a sheet");
  // Reading alone does not judge the shape.
  EXPECT_EQ(readMeshFile(write("one_read.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"))
                .mesh.triangleCount(),
            1);
}

TEST_F(MeshLoadingFlatTest, TiltedSheetIsFlat) {
  // Closed, its sides 1e-6 apart (more than the weld distance): flat in any orientation.
  expectInputError(writeSlab("sheet.obj", 1e-6, true), "flat: all vertices lie in a slab 1e-06");
  EXPECT_TRUE(loadMesh(writeSlab("tilted_block.obj", 0.5, true)).topology.watertight);
}

TEST_F(MeshLoadingFlatTest, ThicknessLimitIsOneTenThousandthOfTheDiagonal) {
  // The diagonal of a 1 x 1 x t box is about 1.414: the limit is 1.414e-4.
  expectInputError(writeSlab("thin.obj", 1.3e-4), "flat: all vertices lie in a slab 0.00013 thick");
  const LoadedMesh loaded = loadMesh(writeSlab("thick.obj", 1.5e-4));
  EXPECT_EQ(loaded.mesh.triangleCount(), 12);
  EXPECT_TRUE(loaded.topology.watertight);
}

TEST_F(MeshLoadingFlatTest, FlatPartBesideASolidIsNotFlat) {
  // A cube and a triangle beside it: the mesh as a whole has volume.
  const std::string cube =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
      "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  const LoadedMesh loaded =
      loadMesh(write("cube_and_fin.obj", cube + "v 3 0 0\nv 4 0 0\nv 3 1 0\nf 9 10 11\n"));
  EXPECT_EQ(loaded.mesh.triangleCount(), 13);
}

}  // namespace
}  // namespace dk
