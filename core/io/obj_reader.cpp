#include "core/io/obj_reader.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <numeric>
#include <optional>
#include <string_view>
#include <vector>

#include "core/util/errors.h"

namespace dk::mesh_io {

namespace {

constexpr std::size_t kReadChunk = 256 * 1024;
// Polygons up to this size are ear-clipped (quadratic to cubic time); larger ones, which no
// modeller writes, are split as fans so that a hostile file cannot make loading slow.
constexpr int kEarClippingMaxCorners = 64;

// Statements that carry no polygon geometry (Wavefront OBJ: attributes, groups, free-form
// geometry); they are skipped silently.
bool isOtherObjStatement(std::string_view word) {
  static constexpr std::string_view kKnown[] = {
      "vt",     "vn",         "vp",        "o",      "g",      "s",        "mg",
      "usemtl", "mtllib",     "usemap",    "maplib", "cstype", "deg",      "bmat",
      "step",   "curv",       "curv2",     "surf",   "parm",   "trim",     "hole",
      "scrv",   "sp",         "end",       "con",    "bevel",  "c_interp", "d_interp",
      "lod",    "shadow_obj", "trace_obj", "ctech",  "stech",  "call",     "csh"};
  return std::find(std::begin(kKnown), std::end(kKnown), word) != std::end(kKnown);
}

// Rows appended to an Eigen matrix whose capacity doubles; conservativeResize of a row-major
// matrix reallocates in place (mremap for large blocks), so growth copies and touches nothing
// twice.
template <class Matrix>
class GrowingRows {
 public:
  typename Matrix::RowXpr append() {
    if (size_ == matrix_.rows())
      matrix_.conservativeResize(std::max<Eigen::Index>(1024, 2 * size_), 3);
    return matrix_.row(size_++);
  }
  Eigen::Index size() const { return size_; }
  Matrix& matrix() { return matrix_; }
  Matrix take() {
    matrix_.conservativeResize(size_, 3);
    return std::move(matrix_);
  }

 private:
  Matrix matrix_;
  Eigen::Index size_ = 0;
};

// A polygon of more than three corners, triangulated once every vertex is known.
struct ObjPolygon {
  Eigen::Index at;  // index of its first triangle among the file's triangles
  int begin;        // its corners: ObjFaces::polygon_corners[begin, begin + n)
  int n;
};

struct ObjFaces {
  GrowingRows<Points> vertices;
  GrowingRows<Triangles> triangles;  // 1-based vertex numbers, negative ones resolved
  std::vector<ObjPolygon> polygons;
  std::vector<int> polygon_corners;  // 1-based, as triangles
  SceneCounts counts;
  long unknown_lines = 0;
  long first_unknown_line = 0;
  std::string first_unknown_word;
  int largest_index = 0;  // with its line, to report forward references
  long largest_index_line = 0;
  long fans = 0;  // polygons split as fans
};

class ObjReader {
 public:
  ObjReader(const std::string& path, const LoadOptions& options)
      : path_(path), max_triangles_(options.max_triangles), max_vertices_(vertexLimit(options)) {}

  ObjFaces read() {
    std::FILE* file = std::fopen(path_.c_str(), "rb");
    if (file == nullptr) throw InputError(path_, "cannot be opened for reading");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
    // Lines are parsed where they were read; a partial last line moves to the front.
    std::vector<char> buffer(kReadChunk);
    std::size_t carried = 0;
    std::uintmax_t offset = 0;
    for (;;) {
      if (carried == buffer.size()) buffer.resize(2 * buffer.size());  // a very long line
      const std::size_t got = std::fread(buffer.data() + carried, 1, buffer.size() - carried, file);
      if (got == 0) break;
      const std::string_view fresh(buffer.data() + carried, got);
      for (std::size_t i = 0; i < fresh.size(); ++i) {
        if (isBinaryByte(static_cast<unsigned char>(fresh[i]))) {
          throw InputError(
              path_, "not an OBJ file: binary data (byte " + std::to_string(offset + i) + ")");
        }
      }
      std::string_view text(buffer.data(), carried + got);
      if (offset == 0 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // BOM
      offset += got;
      // Only the new bytes are searched, so that a file without line breaks stays linear.
      const std::size_t newline = fresh.rfind('\n');
      if (newline == std::string_view::npos) {
        carried += got;
        continue;
      }
      const std::size_t end = static_cast<std::size_t>(fresh.data() + newline + 1 - text.data());
      parseLines(text.substr(0, end));
      const std::string_view rest = text.substr(end);
      std::memmove(buffer.data(), rest.data(), rest.size());
      carried = rest.size();
    }
    if (std::ferror(file)) throw InputError(path_, "read error");
    if (carried > 0) parseLines(std::string_view(buffer.data(), carried));
    return std::move(faces_);
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_, "line " + std::to_string(line_) + ": " + problem);
  }

  void parseLines(std::string_view text) {
    while (!text.empty()) {
      const std::size_t end = text.find('\n');
      const std::string_view line = text.substr(0, end);
      text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
      ++line_;
      parseLine(line);
    }
  }

  void parseLine(std::string_view line) {
    const std::string_view keyword = nextWord(line);
    if (keyword.empty() || keyword[0] == '#') return;
    if (keyword == "v") {
      double x[3];
      for (double& coordinate : x) {
        const std::optional<double> value = parseCoordinate(nextWord(line));
        if (!value) fail("a vertex needs three numeric coordinates");
        coordinate = *value;
      }
      if (faces_.counts.vertices >= INT_MAX / 3) fail("too many vertices for 32-bit indices");
      // Beyond the limit the file is refused once read: count, do not store.
      if (faces_.counts.vertices < max_vertices_) faces_.vertices.append() << x[0], x[1], x[2];
      ++faces_.counts.vertices;
    } else if (keyword == "f" || keyword == "fo") {
      parseFace(line);
    } else if (keyword == "l" || keyword == "p") {
      ++faces_.counts.faces;
      ++faces_.counts.points_and_lines;
    } else if (!isOtherObjStatement(keyword)) {
      if (faces_.unknown_lines++ == 0) {
        faces_.first_unknown_line = line_;
        faces_.first_unknown_word = printable(std::string(keyword));
      }
    }
  }

  // The vertex number of one corner ("v", "v/vt", "v//vn" or "v/vt/vn"), 1-based.
  int parseCorner(std::string_view word) {
    const std::string_view number = word.substr(0, word.find('/'));
    long index = 0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), index);
    if (number.empty() || end != number.data() + number.size() || error != std::errc() ||
        index < INT_MIN / 2 || index > INT_MAX) {
      fail("bad vertex index '" + printable(std::string(word)) + "'");
    }
    if (index == 0) fail("vertex index 0 (OBJ numbers vertices from 1)");
    if (index < 0) {
      const long resolved = faces_.counts.vertices + 1 + index;
      if (resolved < 1) {
        fail("relative vertex index " + std::to_string(index) +
             " reaches before the first vertex (" +
             plural(faces_.counts.vertices, "vertex", "vertices") + " so far)");
      }
      index = resolved;
    }
    if (index > faces_.largest_index) {
      faces_.largest_index = static_cast<int>(index);
      faces_.largest_index_line = line_;
    }
    return static_cast<int>(index);
  }

  void parseFace(std::string_view line) {
    ++faces_.counts.faces;
    corners_.clear();
    for (std::string_view word = nextWord(line); !word.empty(); word = nextWord(line)) {
      corners_.push_back(parseCorner(word));
    }
    const int n = static_cast<int>(corners_.size());
    if (n < 3) {
      ++faces_.counts.points_and_lines;
      return;
    }
    if (n > 3) ++faces_.counts.polygons;
    faces_.counts.triangles += n - 2;
    if (faces_.counts.triangles > max_triangles_) return;  // refused later: only count
    if (n == 3) {
      faces_.triangles.append() << corners_[0], corners_[1], corners_[2];
      return;
    }
    faces_.polygons.push_back({faces_.triangles.size() + polygon_triangles_,
                               static_cast<int>(faces_.polygon_corners.size()), n});
    faces_.polygon_corners.insert(faces_.polygon_corners.end(), corners_.begin(), corners_.end());
    polygon_triangles_ += n - 2;
  }

  const std::string& path_;
  long max_triangles_;
  long max_vertices_;
  long line_ = 0;
  std::vector<int> corners_;            // of the face being read
  Eigen::Index polygon_triangles_ = 0;  // triangles of the polygons so far
  ObjFaces faces_;
};

// Splits polygon `corners` (0-based vertices) into triangles appended to `out`: a quad as a fan
// from its concave corner (as assimp does), larger polygons by ear clipping in the plane of
// their Newell normal, falling back to a fan where no ear is left (self-intersecting or
// degenerate polygons; cleanMesh drops what degenerates). Returns false for a fan fallback.
bool triangulatePolygon(const Points& vertices, const std::vector<int>& corners,
                        std::vector<int>& out) {
  const int n = static_cast<int>(corners.size());
  const Eigen::Vector3d origin = vertices.row(corners[0]).transpose();
  std::vector<Eigen::Vector3d> p(n);
  for (int i = 0; i < n; ++i) p[i] = vertices.row(corners[i]).transpose() - origin;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) normal += p[i].cross(p[(i + 1) % n]);
  auto emit = [&](int a, int b, int c) {
    out.push_back(corners[a]);
    out.push_back(corners[b]);
    out.push_back(corners[c]);
  };
  if (n == 4) {
    int start = 0;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d turn = (p[i] - p[(i + 3) % 4]).cross(p[(i + 1) % 4] - p[i]);
      if (turn.dot(normal) < 0.0) {
        start = (i + 2) % 4;  // the concave corner's opposite diagonal splits it into two
        break;
      }
    }
    emit(start, (start + 1) % 4, (start + 2) % 4);
    emit(start, (start + 2) % 4, (start + 3) % 4);
    return true;
  }
  bool ear_clipped = n <= kEarClippingMaxCorners && normal.squaredNorm() > 0.0;
  std::vector<int> left(n);
  std::iota(left.begin(), left.end(), 0);
  if (ear_clipped) {
    int axis = 0;
    normal.cwiseAbs().maxCoeff(&axis);
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const double sign = normal[axis] > 0.0 ? 1.0 : -1.0;
    auto cross2 = [&](int a, int b, int c) {
      return sign * ((p[b][u] - p[a][u]) * (p[c][v] - p[a][v]) -
                     (p[b][v] - p[a][v]) * (p[c][u] - p[a][u]));
    };
    while (left.size() > 3) {
      const int m = static_cast<int>(left.size());
      int ear = -1;
      for (int i = 0; i < m && ear < 0; ++i) {
        const int a = left[(i + m - 1) % m], b = left[i], c = left[(i + 1) % m];
        if (!(cross2(a, b, c) > 0.0)) continue;  // reflex or flat corner
        bool empty = true;
        for (int j = 0; j < m && empty; ++j) {
          const int q = left[j];
          if (q == a || q == b || q == c) continue;
          empty = !(cross2(a, b, q) >= 0.0 && cross2(b, c, q) >= 0.0 && cross2(c, a, q) >= 0.0);
        }
        if (empty) ear = i;
      }
      if (ear < 0) {
        ear_clipped = false;
        break;
      }
      emit(left[(ear + m - 1) % m], left[ear], left[(ear + 1) % m]);
      left.erase(left.begin() + ear);
    }
  }
  for (std::size_t i = 1; i + 1 < left.size(); ++i) emit(left[0], left[i], left[i + 1]);
  return ear_clipped;
}

}  // namespace

// The OBJ file as a mesh with its own vertex list, and its counts.
std::pair<TriangleMesh, SceneCounts> readObj(const std::string& path, const LoadOptions& options,
                                             LoadReport& report) {
  ObjFaces obj = ObjReader(path, options).read();
  SceneCounts& counts = obj.counts;
  if (counts.vertices == 0 && counts.faces == 0) {
    if (obj.unknown_lines > 0) {
      throw InputError(path, "not an OBJ file: no vertex or face statements (line " +
                                 std::to_string(obj.first_unknown_line) + " begins with '" +
                                 obj.first_unknown_word + "')");
    }
    throw InputError(path, "no vertices or faces in the file");
  }
  if (counts.triangles > options.max_triangles || counts.vertices > vertexLimit(options)) {
    return {TriangleMesh{}, counts};  // refused by readMeshFile
  }
  if (obj.largest_index > counts.vertices) {
    throw InputError(path, "line " + std::to_string(obj.largest_index_line) + ": vertex index " +
                               std::to_string(obj.largest_index) + " out of range (the file has " +
                               plural(counts.vertices, "vertex", "vertices") + ")");
  }
  TriangleMesh mesh;
  mesh.vertices = obj.vertices.take();
  mesh.triangles = obj.triangles.take();
  mesh.triangles.array() -= 1;
  if (!obj.polygons.empty()) {
    // Triangulate the polygons and merge their triangles back in file order.
    std::vector<int> corners;
    std::vector<int> split;
    Triangles merged(counts.triangles, 3);
    Eigen::Index from = 0;  // next row of mesh.triangles
    Eigen::Index out = 0;
    for (const ObjPolygon& polygon : obj.polygons) {
      while (out < polygon.at) merged.row(out++) = mesh.triangles.row(from++);
      corners.assign(obj.polygon_corners.begin() + polygon.begin,
                     obj.polygon_corners.begin() + polygon.begin + polygon.n);
      for (int& corner : corners) --corner;
      split.clear();
      if (!triangulatePolygon(mesh.vertices, corners, split)) ++obj.fans;
      for (std::size_t t = 0; t < split.size(); t += 3) {
        merged.row(out++) << split[t], split[t + 1], split[t + 2];
      }
    }
    while (from < mesh.triangles.rows()) merged.row(out++) = mesh.triangles.row(from++);
    mesh.triangles = std::move(merged);
  }
  if (obj.unknown_lines > 0) {
    report.warnings.push_back("ignored " +
                              plural(obj.unknown_lines, "unrecognised line", "unrecognised lines") +
                              " (the first, line " + std::to_string(obj.first_unknown_line) +
                              ", begins with '" + obj.first_unknown_word + "')");
  }
  if (obj.fans > 0) {
    report.warnings.push_back("split " + plural(obj.fans, "polygon", "polygons") +
                              " as fans (more than " + std::to_string(kEarClippingMaxCorners) +
                              " corners, or no ear: self-intersecting or degenerate)");
  }
  counts.meshes = 1;
  return {std::move(mesh), counts};
}

}  // namespace dk::mesh_io
