// The only file that sees assimp: the rest of core gets a plain TriangleMesh. OBJ and STL have
// readers of their own (obj_reader, binary_stl_reader, ascii_stl_reader); OFF and PLY files are
// checked (mesh_file_checks, ply_file_check) before assimp reads them.
#include "core/io/mesh_loading.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <sstream>
#include <utility>
#include <vector>

#include "core/io/ascii_stl_reader.h"
#include "core/io/binary_stl_reader.h"
#include "core/io/mesh_file_checks.h"
#include "core/io/mesh_file_reading.h"
#include "core/io/obj_reader.h"
#include "core/io/ply_file_check.h"
#include "core/mesh/mesh_repair.h"
#include "core/util/errors.h"
#include "core/util/number_text.h"

namespace dk {
namespace {

// The readers and checks this file dispatches to, and what they share.
using mesh_io::AssimpInput;
using mesh_io::checkOff;
using mesh_io::checkPly;
using mesh_io::checkStl;
using mesh_io::lowerCase;
using mesh_io::plural;
using mesh_io::readAsciiStl;
using mesh_io::readBinaryStl;
using mesh_io::readObj;
using mesh_io::SceneCounts;
using mesh_io::tooManyVertices;
using mesh_io::vertexLimit;

namespace fs = std::filesystem;

constexpr std::size_t kMaxReasonLength = 160;
constexpr double kSmallestExtent = 1e-100;  // bounding-box diagonal, input units
constexpr double kLargestExtent = 1e100;
// Thinner than this fraction of the bounding-box diagonal, a mesh is flat: a sheet with no
// volume between its sides, which the model (a closed surface around a solid) cannot represent
// and no two-finger grasp closes around. A sheet of paper on an A4 page is 3e-4 of its
// diagonal; float32 geometry (Embree) resolves 1e-7.
constexpr double kFlatThickness = 1e-4;

// assimp's messages may span lines, end with a period and repeat the full path.
std::string oneLine(std::string reason, const std::string& path) {
  for (std::size_t at = reason.find(path); !path.empty() && at != std::string::npos;
       at = reason.find(path, at)) {
    const std::string name = fs::path(path).filename().string();
    reason.replace(at, path.size(), name);
    at += name.size();
  }
  std::string line;
  for (char c : reason) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (space && (line.empty() || line.back() == ' ')) continue;
    const auto u = static_cast<unsigned char>(c);
    line += space ? ' ' : (u >= 32 && u < 127) ? c : '?';
  }
  while (!line.empty() && (line.back() == ' ' || line.back() == '.')) line.pop_back();
  if (line.size() > kMaxReasonLength) line = line.substr(0, kMaxReasonLength - 3) + "...";
  return line.empty() ? "unknown reason" : line;
}

// assimp reports a missing or unreadable file as a parse failure; say what is really wrong.
std::uintmax_t checkReadable(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory) {
    throw InputError(path, "cannot be accessed: " + lowerCase(error.message()));
  }
  if (!fs::exists(status)) throw InputError(path, "file not found");
  if (fs::is_directory(status)) throw InputError(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw InputError(path, "not a regular file");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    const int code = errno;
    throw InputError(path, "cannot be opened for reading: " + lowerCase(std::strerror(code)));
  }
  std::fclose(file);
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw InputError(path, "cannot read its size: " + lowerCase(error.message()));
  if (size == 0) throw InputError(path, "empty file");
  return size;
}

// A mesh of the scene placed by the node graph.
struct Instance {
  const aiMesh* mesh;
  Eigen::Matrix4d transform;  // mesh frame to scene (input) frame
};

std::vector<Instance> collectInstances(const aiScene& scene) {
  std::vector<Instance> instances;
  if (scene.mRootNode == nullptr) return instances;
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack{
      {scene.mRootNode, Eigen::Matrix4d::Identity()}};
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    Eigen::Matrix4d local;
    const aiMatrix4x4& m = node->mTransformation;
    local << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
        m.d3, m.d4;
    const Eigen::Matrix4d transform = parent * local;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      if (node->mMeshes[i] < scene.mNumMeshes) {
        instances.push_back({scene.mMeshes[node->mMeshes[i]], transform});
      }
    }
    // Reverse push keeps children in file order.
    for (unsigned i = node->mNumChildren; i-- > 0;) {
      if (node->mChildren[i] != nullptr) stack.emplace_back(node->mChildren[i], transform);
    }
  }
  return instances;
}

SceneCounts countScene(const std::vector<Instance>& instances) {
  SceneCounts counts;
  counts.meshes = static_cast<long>(instances.size());
  for (const Instance& instance : instances) {
    const aiMesh& mesh = *instance.mesh;
    counts.vertices += mesh.mNumVertices;
    counts.faces += mesh.mNumFaces;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const long n = mesh.mFaces[f].mNumIndices;
      if (n < 3) ++counts.points_and_lines;
      if (n > 3) ++counts.polygons;
      counts.triangles += std::max(0L, n - 2);
    }
  }
  return counts;
}

TriangleMesh copyTriangles(const std::string& path, const std::vector<Instance>& instances,
                           long vertex_count, long triangle_count) {
  TriangleMesh mesh;
  mesh.vertices.resize(vertex_count, 3);
  mesh.triangles.resize(triangle_count, 3);
  Eigen::Index v_next = 0;
  Eigen::Index t_next = 0;
  for (const Instance& instance : instances) {
    const aiMesh& source = *instance.mesh;
    const Eigen::Index offset = v_next;
    if (instance.transform.isIdentity(0.0)) {  // the common case: no scene graph to speak of
      for (unsigned i = 0; i < source.mNumVertices; ++i) {
        const aiVector3D& p = source.mVertices[i];
        mesh.vertices.row(v_next++) << p.x, p.y, p.z;
      }
    } else {
      for (unsigned i = 0; i < source.mNumVertices; ++i) {
        const aiVector3D& p = source.mVertices[i];
        const Eigen::Vector4d p_scene = instance.transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
        mesh.vertices.row(v_next++) = p_scene.head<3>().transpose() / p_scene.w();
      }
    }
    // A mirroring transform turns the winding inside out; undo it so normals stay outward.
    const bool mirrored = instance.transform.topLeftCorner<3, 3>().determinant() < 0.0;
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        const unsigned index = face.mIndices[mirrored ? (3 - k) % 3 : k];
        if (index >= source.mNumVertices) {
          throw InputError(path, "face refers to vertex " + std::to_string(index) + " of " +
                                     std::to_string(source.mNumVertices));
        }
        mesh.triangles(t_next, k) = static_cast<int>(offset + index);
      }
      ++t_next;
    }
  }
  mesh.triangles.conservativeResize(t_next, 3);
  return mesh;
}

// Every other format: assimp, after the checks above for STL and OFF.
std::pair<TriangleMesh, SceneCounts> readWithAssimp(const std::string& path,
                                                    const AssimpInput& input,
                                                    const LoadOptions& options) {
  // No logger is created, so assimp's default null logger keeps it silent. Welding and
  // degenerate removal are left to cleanMesh so that the counts are ours (and because
  // aiProcess_JoinIdenticalVertices alone costs three times an OBJ parse); triangulation is
  // applied after the triangle count has been checked.
  Assimp::Importer importer;
  const unsigned read_flags = aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  try {
    scene = input.memory ? importer.ReadFileFromMemory(input.memory->data(), input.memory->size(),
                                                       read_flags, input.hint.c_str())
                         : importer.ReadFile(path, read_flags);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, "cannot be read as a mesh: " + oneLine(e.what(), path));
  }
  if (scene == nullptr) {
    // assimp catches std::bad_alloc and reports its what() as the error: out of memory is not
    // bad input (exit 1, not 3). The whole message must match: assimp's messages quote the
    // file (regression: stl_solid_named_bad_alloc.stl, found by the fuzzer, was "out of memory").
    const std::string error = importer.GetErrorString();
    if (error == std::bad_alloc().what()) throw std::bad_alloc();
    throw InputError(path, "cannot be read as a mesh: " + oneLine(error, path));
  }

  std::vector<Instance> instances = collectInstances(*scene);
  const SceneCounts counts = countScene(instances);
  if (counts.vertices > INT_MAX || counts.faces > INT_MAX) {
    throw InputError(path, "too many vertices or faces for 32-bit indices");
  }
  if (counts.triangles > options.max_triangles || counts.vertices > vertexLimit(options)) {
    return {TriangleMesh{}, counts};  // refused by readMeshFile
  }
  if (scene->mNumMeshes > 0 && instances.empty()) {
    throw InputError(path, "no mesh is placed in the scene graph");
  }
  if (counts.triangles == 0) return {TriangleMesh{}, counts};  // refused
  if (counts.polygons > 0) {
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
    if (scene == nullptr) {
      throw InputError(path, "triangulation failed: " + oneLine(importer.GetErrorString(), path));
    }
    instances = collectInstances(*scene);
  }
  const SceneCounts triangulated = countScene(instances);
  TriangleMesh mesh = copyTriangles(path, instances, triangulated.vertices, triangulated.triangles);
  return {std::move(mesh), counts};
}

// The extent of the mesh across its plane of least spread (the eigenvector of the smallest
// eigenvalue of the vertices' covariance): 0 for a flat mesh, and the thickness of a thin slab.
double thicknessAcrossBestPlane(const TriangleMesh& mesh) {
  const Eigen::RowVector3d centroid = mesh.vertices.colwise().mean();
  const Eigen::MatrixX3d centred = mesh.vertices.rowwise() - centroid;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(centred.transpose() * centred);
  const Eigen::VectorXd across = centred * solver.eigenvectors().col(0);  // ascending order
  return across.maxCoeff() - across.minCoeff();
}

// Refuses a flat or nearly flat mesh (see kFlatThickness).
void checkNotFlat(const std::string& path, const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (int i = 0; i < mesh.vertexCount(); ++i) box.extend(mesh.vertices.row(i).transpose());
  const double diagonal = box.diagonal().norm();
  const double thickness = thicknessAcrossBestPlane(mesh);
  if (thickness >= kFlatThickness * diagonal) return;
  std::ostringstream text;
  text.precision(3);
  text << "flat: all vertices lie in a slab " << thickness << " thick, under " << kFlatThickness
       << " of the bounding-box diagonal (" << diagonal
       << "); the grasp model needs a solid with volume, not a sheet";
  throw InputError(path, text.str());
}

}  // namespace

std::vector<std::string> LoadedMesh::warnings() const {
  std::vector<std::string> all = report.warnings;
  for (const std::string& w : topologyWarnings(topology)) all.push_back(w);
  if (orientation.faces_flipped > 0)
    all.push_back("orientation: " + std::to_string(orientation.faces_flipped) +
                  " faces flipped to agree with their neighbours");
  if (!orientation.consistent)
    all.push_back("orientation: no consistent orientation exists; normals may be wrong");
  return all;
}

void validate(const LoadOptions& options) {
  if (!(options.weld_tolerance >= 0.0 && options.weld_tolerance <= 0.1))
    throw OptionError("load.weld_tolerance",
                      "must lie in [0, 0.1] (relative to the bounding-box diagonal), got " +
                          exactDigits(options.weld_tolerance));
  if (options.max_triangles <= 0 || options.max_triangles > INT_MAX)
    throw OptionError("load.max_triangles", "must lie in [1, " + std::to_string(INT_MAX) +
                                                "], got " + std::to_string(options.max_triangles));
}

LoadedMesh readMeshFile(const std::string& path, const LoadOptions& options) {
  validate(options);
  const std::uintmax_t size = checkReadable(path);

  LoadedMesh loaded;
  LoadReport& report = loaded.report;
  std::string extension = fs::path(path).extension().string();
  report.format = lowerCase(extension.empty() ? extension : extension.substr(1));

  // OBJ and STL have readers of their own (readObj, readBinaryStl, readAsciiStl; checkStl tells
  // binary from ASCII); OFF and PLY are checked before assimp reads them.
  long merged_corners = 0;
  auto [mesh, counts] = [&]() -> std::pair<TriangleMesh, SceneCounts> {
    if (report.format == "obj") return readObj(path, options, report);
    AssimpInput input;
    if (report.format == "stl") input = checkStl(path, size, options, report);
    if (input.binary_stl_facets)
      return readBinaryStl(path, *input.binary_stl_facets, merged_corners);
    if (input.ascii_stl) return readAsciiStl(path, options, report, merged_corners);
    if (report.format == "off") input = checkOff(path, options);
    if (report.format == "ply") input = checkPly(path, size, options);
    return readWithAssimp(path, input, options);
  }();
  report.vertices_welded = static_cast<int>(merged_corners);
  report.file_vertices = static_cast<int>(counts.vertices);
  report.file_faces = static_cast<int>(counts.faces);
  report.meshes_merged = static_cast<int>(counts.meshes);
  report.polygons_triangulated = static_cast<int>(counts.polygons);
  if (counts.triangles > options.max_triangles) {
    throw InputError(path, "too many triangles: " + std::to_string(counts.triangles) + " (limit " +
                               std::to_string(options.max_triangles) + ")");
  }
  if (counts.vertices > vertexLimit(options)) throw tooManyVertices(path, counts.vertices, options);
  if (counts.triangles == 0) {
    throw InputError(path, counts.points_and_lines > 0
                               ? "no triangles in the file (only points and lines)"
                               : "no triangles in the file");
  }

  // Only referenced vertices matter: unreferenced garbage is removed by cleanMesh later.
  std::vector<char> referenced(mesh.vertexCount(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    for (int k = 0; k < 3; ++k) referenced[mesh.triangles(f, k)] = 1;
  }
  Eigen::AlignedBox3d box;
  int non_finite_unused = 0;
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    const bool finite = mesh.vertices.row(i).allFinite();
    if (referenced[i] && !finite) {
      // Numbered as the file numbers its vertices: OBJ from 1, the others from 0.
      throw InputError(path, "NaN or Inf vertex coordinate (vertex " +
                                 std::to_string(report.format == "obj" ? i + 1 : i) + ")");
    }
    if (referenced[i]) box.extend(mesh.vertices.row(i).transpose());
    if (!referenced[i] && !finite) ++non_finite_unused;
  }
  if (!(box.diagonal().norm() > 0.0)) {
    throw InputError(path, "zero extent: all vertices coincide");
  }
  // Areas and volumes take the diagonal's square and cube: keep them far from overflow and
  // underflow. Only text formats read into doubles (OBJ) can get there; float32 stops at 3e38.
  const double diagonal = box.diagonal().stableNorm();  // no overflow on the way
  if (!(diagonal >= kSmallestExtent && diagonal <= kLargestExtent)) {
    std::ostringstream text;
    text.precision(3);
    text << "extent out of range: the bounding-box diagonal is " << diagonal
         << " (must lie in [1e-100, 1e+100])";
    throw InputError(path, text.str());
  }
  loaded.mesh = std::move(mesh);

  report.notes.push_back("read " + plural(counts.vertices, "vertex", "vertices") + " and " +
                         plural(counts.faces, "face", "faces") + " (" +
                         (report.format.empty() ? std::string("no extension") : report.format) +
                         ")");
  if (counts.meshes > 1) {
    report.notes.push_back("merged " + plural(counts.meshes, "mesh", "meshes"));
  }
  if (counts.polygons > 0) {
    report.notes.push_back("triangulated " + plural(counts.polygons, "polygon", "polygons"));
  }
  if (counts.points_and_lines > 0) {
    report.warnings.push_back("dropped " +
                              plural(counts.points_and_lines, "point or line", "points and lines"));
  }
  if (non_finite_unused > 0) {
    report.warnings.push_back(plural(non_finite_unused, "unused vertex", "unused vertices") +
                              " with NaN or Inf coordinates (removed)");
  }
  return loaded;
}

LoadedMesh loadMesh(const std::string& path, const LoadOptions& options) {
  LoadedMesh loaded = readMeshFile(path, options);
  TriangleMesh& mesh = loaded.mesh;
  LoadReport& report = loaded.report;
  const int file_triangles = mesh.triangleCount();

  const CleanReport clean = cleanMesh(mesh, options.weld_tolerance);
  if (mesh.triangleCount() == 0) {
    std::string why = "no triangles left after cleaning: all " + std::to_string(file_triangles) +
                      " were degenerate or duplicates";
    if (clean.near_vertices_welded > 0) {
      std::ostringstream text;
      text.precision(3);
      text << " once vertices closer than " << clean.weld_distance << " (" << options.weld_tolerance
           << " of the bounding-box diagonal) were welded: the parts are thinner than that";
      why += text.str();
    }
    throw InputError(path, why);
  }
  checkNotFlat(path, mesh);
  report.vertices_welded += clean.vertices_welded;  // after the corners merged while reading
  report.unused_vertices_removed = clean.unused_vertices_removed;
  report.degenerate_faces_dropped = clean.degenerate_faces_dropped;
  report.duplicate_faces_dropped = clean.duplicate_faces_dropped;
  report.fin_faces_dropped = clean.fin_faces_dropped;

  if (report.vertices_welded > clean.vertices_welded) {
    const int merged = report.vertices_welded - clean.vertices_welded;
    report.notes.push_back("merged " + plural(merged, "facet corner", "facet corners") +
                           " at identical positions");
  }
  if (clean.vertices_welded > 0) {
    std::ostringstream distance;
    distance.precision(3);
    distance << clean.weld_distance;
    report.notes.push_back("welded " + plural(clean.vertices_welded, "vertex", "vertices") +
                           (clean.weld_distance > 0.0
                                ? " closer than " + distance.str() + " input units"
                                : std::string(" at identical positions")));
  }
  if (clean.unused_vertices_removed > 0) {
    report.notes.push_back(
        "removed " + plural(clean.unused_vertices_removed, "unused vertex", "unused vertices"));
  }
  if (clean.degenerate_faces_dropped > 0) {
    report.warnings.push_back(
        "dropped " + plural(clean.degenerate_faces_dropped, "degenerate face", "degenerate faces") +
        " (repeated vertex or zero area)");
  }
  const int same_winding = clean.duplicate_faces_dropped - clean.fin_faces_dropped;
  if (same_winding > 0) {
    report.warnings.push_back("dropped " +
                              plural(same_winding, "duplicate face", "duplicate faces"));
  }
  if (clean.fin_faces_dropped > 0) {
    report.warnings.push_back(
        "dropped " + plural(clean.fin_faces_dropped, "face", "faces") +
        " present with both windings (a zero-thickness fin or the wall between touching solids)");
  }
  report.notes.push_back("result: " + plural(mesh.vertexCount(), "vertex", "vertices") + ", " +
                         plural(mesh.triangleCount(), "triangle", "triangles"));

  // Consistent orientation first: the topology, the normalisation and every later stage read
  // the repaired winding.
  loaded.orientation = repairOrientation(mesh);
  loaded.topology = analyzeTopology(mesh);
  return loaded;
}

}  // namespace dk
