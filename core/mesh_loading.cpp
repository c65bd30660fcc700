// The only file that sees assimp: the rest of core gets a plain TriangleMesh.
#include "core/mesh_loading.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <new>
#include <numeric>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "core/errors.h"
#include "core/mesh_repair.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kBinaryStlHeader = 84;  // 80-byte comment + uint32 triangle count
constexpr std::size_t kBinaryStlFacet = 50;   // normal, 3 vertices (float32) + uint16
constexpr std::size_t kTextProbeBytes = 512;
constexpr int kAssimpOffMaxPolygon = 9;  // assimp's OFF reader drops larger faces silently
constexpr std::size_t kMaxReasonLength = 160;
constexpr double kSmallestExtent = 1e-100;  // bounding-box diagonal, input units
constexpr double kLargestExtent = 1e100;

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string plural(long n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Quoted file content must not smuggle control bytes (or a NUL that ends what()) into a message.
std::string printable(const std::string& text, std::size_t max_length = 20) {
  std::string out;
  for (char c : text.substr(0, max_length)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 32 && u < 127) ? c : '?';
  }
  return out;
}

// Blanks within a line of a text format.
bool isLineSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Bytes no text file holds (NUL and the other C0 controls but TAB, LF, VT, FF, CR, and DEL).
bool isBinaryByte(unsigned char c) {
  return (c < 32 && c != '\t' && c != '\n' && c != '\v' && c != '\f' && c != '\r') || c == 127;
}

std::string_view nextWord(std::string_view& line) {
  std::size_t begin = 0;
  while (begin < line.size() && isLineSpace(line[begin])) ++begin;
  std::size_t end = begin;
  while (end < line.size() && !isLineSpace(line[end])) ++end;
  const std::string_view word = line.substr(begin, end - begin);
  line.remove_prefix(end);
  return word;
}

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

void validateOptions(const LoadOptions& options) {
  if (!(options.weld_tolerance >= 0.0 && options.weld_tolerance <= 0.1)) {
    throw UsageError(
        "weld tolerance must lie in [0, 0.1] (relative to the bounding-box "
        "diagonal), got " +
        std::to_string(options.weld_tolerance));
  }
  if (options.max_triangles <= 0 || options.max_triangles > INT_MAX) {
    throw UsageError("max_triangles must lie in [1, " + std::to_string(INT_MAX) + "], got " +
                     std::to_string(options.max_triangles));
  }
}

// A mesh of T triangles uses at most 3T vertices: more than that in a file are unused ones, so
// the triangle limit bounds the memory a file's vertex list may take too.
long vertexLimit(const LoadOptions& options) { return 3 * options.max_triangles; }

InputError tooManyVertices(const std::string& path, long long vertices,
                           const LoadOptions& options) {
  return InputError(path, "too many vertices: " + std::to_string(vertices) + " (limit " +
                              std::to_string(vertexLimit(options)) +
                              ", three per triangle of the triangle limit)");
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

std::string readFile(const std::string& path, std::size_t max_bytes = SIZE_MAX) {
  std::ifstream in(path, std::ios::binary);
  std::string data;
  if (max_bytes == SIZE_MAX) {
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } else {
    data.resize(max_bytes);
    in.read(data.data(), static_cast<std::streamsize>(max_bytes));
    data.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path, "read error");
  return data;
}

// What to hand to assimp: the file itself, or a repaired copy in memory.
struct AssimpInput {
  std::optional<std::string> memory;  // when set, read this instead of the file
  std::string hint;                   // format hint for reading from memory
  /// Set for a binary STL, with the facet count its header gives: read by readBinaryStl.
  std::optional<std::uint32_t> binary_stl_facets;
};

// assimp holds every facet of an ASCII STL in memory (some 370 bytes a triangle) before the
// triangles could be counted; its "vertex" keywords are counted here first, streaming, so that
// a file over the limit is refused before it is parsed.
void checkAsciiStlCount(const std::string& path, const LoadOptions& options) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(path, "cannot be opened for reading");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
  constexpr std::string_view kKeyword = "vertex";
  constexpr std::size_t kChunk = 1 << 20;
  std::vector<char> buffer(kChunk + kKeyword.size());
  std::size_t carried = 0;  // the last bytes of the previous chunk: a keyword may straddle two
  long long vertices = 0;
  for (std::size_t got; (got = std::fread(buffer.data() + carried, 1, kChunk, file)) > 0;) {
    const std::string_view text(buffer.data(), carried + got);
    for (std::size_t at = text.find(kKeyword); at != std::string_view::npos;
         at = text.find(kKeyword, at + kKeyword.size())) {
      ++vertices;
    }
    carried = std::min(text.size(), kKeyword.size() - 1);  // too short to hold a counted one
    std::memmove(buffer.data(), text.data() + text.size() - carried, carried);
  }
  if (std::ferror(file)) throw InputError(path, "read error");
  if (vertices / 3 > options.max_triangles) {
    throw InputError(path, "too many triangles: " + std::to_string(vertices / 3) + " (limit " +
                               std::to_string(options.max_triangles) + ")");
  }
}

// assimp tells binary from ASCII STL by whether the header's triangle count matches the file
// size; when the count lies it reports "failed to determine STL storage representation", or,
// if the 80-byte header starts with "solid", reads the binary as an empty ASCII STL. Checking
// here lets the message say what is wrong.
AssimpInput checkStl(const std::string& path, std::uintmax_t size, const LoadOptions& options,
                     LoadReport& report) {
  const std::string head = readFile(path, std::max(kTextProbeBytes, kBinaryStlHeader));
  std::uint32_t count = 0;
  if (head.size() >= kBinaryStlHeader) std::memcpy(&count, head.data() + 80, sizeof count);
  const std::uintmax_t expected = kBinaryStlHeader + kBinaryStlFacet * std::uintmax_t{count};
  const bool exact_binary = head.size() >= kBinaryStlHeader && expected == size;

  if (!exact_binary) {
    const std::size_t first = head.find_first_not_of(" \t\r\n\f\v");
    const bool text = std::none_of(head.begin(), head.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u == 0 || (u < 32 && !std::isspace(u)) || u == 127;
    });
    if (text) {
      if (first != std::string::npos && head.compare(first, 5, "solid") == 0) {
        checkAsciiStlCount(path, options);
        return {};
      }
      throw InputError(path, "not an STL file: text that does not start with 'solid'");
    }
    if (size < kBinaryStlHeader) {
      throw InputError(path, "truncated binary STL: " + std::to_string(size) +
                                 " bytes, shorter than the 84-byte header");
    }
    const std::uintmax_t held = (size - kBinaryStlHeader) / kBinaryStlFacet;
    if (expected > size) {
      throw InputError(path, "binary STL header claims " + std::to_string(count) +
                                 " triangles but the file holds " + std::to_string(held) +
                                 " (truncated or corrupt)");
    }
  }
  if (count == 0) throw InputError(path, "binary STL holds no triangles");
  if (count > static_cast<std::uintmax_t>(options.max_triangles)) {
    throw InputError(path, "too many triangles: " + std::to_string(count) + " (limit " +
                               std::to_string(options.max_triangles) + ")");
  }
  if (!exact_binary) {
    // Some writers pad the file: the header's count is trusted, the rest ignored.
    report.warnings.push_back("binary STL has " + std::to_string(size - expected) +
                              " bytes after its last triangle (ignored)");
  }
  AssimpInput binary;
  binary.binary_stl_facets = count;
  return binary;
}

// The lines of a text that hold more than a comment, one at a time (only what the header's
// counts ask for is ever looked at, so trailing junk costs no memory), with line numbers.
class ContentLines {
 public:
  explicit ContentLines(std::string_view text) : rest_(text) {}

  /// Sets `line` to the next line with content, its comment cut off; false at the end.
  bool next(std::string& line) {
    while (!rest_.empty()) {
      const std::size_t end = rest_.find('\n');
      std::string_view raw = rest_.substr(0, end);
      rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
      ++number_;
      raw = raw.substr(0, raw.find('#'));
      if (raw.find_first_not_of(" \t\r\f\v") != std::string_view::npos) {
        line.assign(raw);
        ++taken_;
        return true;
      }
    }
    return false;
  }
  long number() const { return number_; }  ///< 1-based number of the line last returned
  long taken() const { return taken_; }    ///< lines returned so far

 private:
  std::string_view rest_;
  long number_ = 0;
  long taken_ = 0;
};

// assimp's OFF reader takes comment lines inside the face list for faces and drops as many real
// faces from the end (CGAL writes such comments), clamps out-of-range indices and skips
// polygons of more than 9 vertices. So the file is checked here and handed to assimp as a
// plain OFF without comments.
AssimpInput checkOff(const std::string& path, const LoadOptions& options) {
  const std::string text = readFile(path);
  ContentLines lines(text);
  std::string line;
  if (!lines.next(line)) throw InputError(path, "not an OFF file: only comments and blank lines");

  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  bool homogeneous = false;
  const std::size_t off_at = keyword.size() >= 3 ? keyword.size() - 3 : 0;
  if (keyword.size() >= 3 && keyword.compare(off_at, 3, "OFF") == 0) {
    std::string rest = keyword.substr(0, off_at);
    if (rest.rfind("ST", 0) == 0) rest = rest.substr(2);
    if (!rest.empty() && rest[0] == 'C') rest = rest.substr(1);
    if (!rest.empty() && rest[0] == 'N') rest = rest.substr(1);
    if (!rest.empty() && rest[0] == '4') {
      homogeneous = true;
      rest = rest.substr(1);
    }
    if (rest == "n") {
      throw InputError(path, "OFF files of other than 3 dimensions are not supported");
    }
    if (!rest.empty()) throw InputError(path, "unknown OFF header '" + printable(keyword) + "'");
  } else if (keyword.empty() || !std::isdigit(static_cast<unsigned char>(keyword[0]))) {
    throw InputError(path, "not an OFF file: the first word is '" + printable(keyword) + "'");
  } else {
    header.str(line);  // no keyword: the counts start the file
    header.clear();
  }

  // The three counts may share the keyword's line or follow on the next lines.
  long counts[3] = {-1, -1, 0};
  int have = 0;
  for (;;) {
    std::string token;
    while (have < 3 && header >> token) {
      char* end = nullptr;
      counts[have] = std::strtol(token.c_str(), &end, 10);
      if (*end != '\0' || counts[have] < 0) {
        throw InputError(path, "invalid OFF header: bad count '" + printable(token) + "'");
      }
      ++have;
    }
    if (have >= 2) break;  // the edge count is optional in practice
    if (!lines.next(line)) throw InputError(path, "invalid OFF header: missing counts");
    header.str(line);
    header.clear();
  }
  const long vertex_count = counts[0];
  const long face_count = counts[1];
  if (vertex_count == 0 || face_count == 0) throw InputError(path, "OFF file holds no faces");
  if (vertex_count > INT_MAX / 3 || face_count > options.max_triangles) {
    throw InputError(path, "too many faces: " + std::to_string(face_count) + " faces and " +
                               std::to_string(vertex_count) + " vertices (limit " +
                               std::to_string(options.max_triangles) + " triangles)");
  }
  if (vertex_count > vertexLimit(options)) throw tooManyVertices(path, vertex_count, options);
  const long header_lines = lines.taken();
  auto nextDataLine = [&] {
    if (!lines.next(line)) {
      throw InputError(path, "OFF header claims " + std::to_string(vertex_count) +
                                 " vertices and " + std::to_string(face_count) +
                                 " faces but the file holds " +
                                 std::to_string(lines.taken() - header_lines) + " data lines");
    }
  };

  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << vertex_count << ' ' << face_count << " 0\n";
  for (long i = 0; i < vertex_count; ++i) {
    nextDataLine();
    const long number = lines.number();
    const char* cursor = line.c_str();
    double x[4] = {0.0, 0.0, 0.0, 1.0};
    for (int k = 0; k < (homogeneous ? 4 : 3); ++k) {
      char* end = nullptr;
      x[k] = std::strtod(cursor, &end);
      if (end == cursor) {
        throw InputError(path, "vertex " + std::to_string(i) + " (line " + std::to_string(number) +
                                   "): expected " + (homogeneous ? "4" : "3") + " coordinates");
      }
      cursor = end;
    }
    out << x[0] / x[3] << ' ' << x[1] / x[3] << ' ' << x[2] / x[3] << '\n';
  }
  long triangles = 0;
  for (long f = 0; f < face_count; ++f) {
    nextDataLine();
    const long number = lines.number();
    std::istringstream face(line);
    long n = -1;
    face >> n;
    if (!face || n < 1) {
      throw InputError(path, "face " + std::to_string(f) + " (line " + std::to_string(number) +
                                 "): expected a vertex count");
    }
    if (n > kAssimpOffMaxPolygon) {
      throw InputError(path, "face " + std::to_string(f) + " (line " + std::to_string(number) +
                                 ") has " + std::to_string(n) +
                                 " vertices: OFF polygons of more than 9 are not supported");
    }
    out << n;
    for (long k = 0; k < n; ++k) {
      long index = -1;
      if (!(face >> index) || index < 0 || index >= vertex_count) {
        throw InputError(path, "face " + std::to_string(f) + " (line " + std::to_string(number) +
                                   "): missing or out-of-range vertex index");
      }
      out << ' ' << index;
    }
    out << '\n';
    triangles += std::max(0L, n - 2);
  }
  if (triangles > options.max_triangles) {
    throw InputError(path, "too many triangles: " + std::to_string(triangles) + " (limit " +
                               std::to_string(options.max_triangles) + ")");
  }
  return {std::move(out).str(), "off", std::nullopt};
}

// assimp's PLY reader believes the header: when an element count lies, it reads the next
// element's data as this one's (faces as vertices) or repeats the last face, and returns a
// wrong mesh without complaint. So the data is walked here against the header first: an ASCII
// element instance is one line of exactly its properties' tokens, a binary one the bytes its
// property types and list counts say.
struct PlyProperty {
  int size = 0;        // bytes of a scalar, or of a list item
  int count_size = 0;  // bytes of a list's count; 0 for a scalar
  bool integer_count = true;
  bool signed_items = true;
  bool vertex_indices = false;  // a face's corner list: its items must name existing vertices
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

int plyTypeSize(const std::string& type) {
  static const std::pair<const char*, int> kTypes[] = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  for (const auto& [name, size] : kTypes) {
    if (type == name) return size;
  }
  return 0;
}

AssimpInput checkPly(const std::string& path, std::uintmax_t size, const LoadOptions& options) {
  const std::string data = readFile(path);
  std::size_t at = 0;
  long line_number = 0;
  auto nextLine = [&]() -> std::optional<std::string_view> {
    if (at >= data.size()) return std::nullopt;
    std::size_t end = data.find('\n', at);
    if (end == std::string::npos) end = data.size();
    std::string_view line(data.data() + at, end - at);
    at = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  };
  auto fail = [&](const std::string& problem) -> InputError {
    return InputError(path,
                      "invalid PLY header (line " + std::to_string(line_number) + "): " + problem);
  };

  const std::optional<std::string_view> magic = nextLine();
  if (!magic || *magic != "ply")
    throw InputError(path, "not a PLY file: it does not start with 'ply'");
  std::string format;
  std::vector<PlyElement> elements;
  for (;;) {
    const std::optional<std::string_view> line = nextLine();
    if (!line) throw fail("no 'end_header'");
    std::istringstream words{std::string(*line)};
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string version;
      words >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw fail("unknown format '" + printable(format) + "'");
      }
    } else if (keyword == "element") {
      PlyElement element;
      std::string count;
      words >> element.name >> count;
      char* end = nullptr;
      element.count = std::strtoll(count.c_str(), &end, 10);
      if (count.empty() || *end != '\0' || element.count < 0) {
        throw fail("bad count '" + printable(count) + "' for element '" + printable(element.name) +
                   "'");
      }
      elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (elements.empty()) throw fail("a property before any element");
      std::string type;
      words >> type;
      PlyProperty property;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        property.count_size = plyTypeSize(count_type);
        property.integer_count =
            count_type.find("float") == std::string::npos && count_type != "double";
        property.size = plyTypeSize(item_type);
        property.signed_items = item_type.find('u') == std::string::npos;
        std::string name;
        words >> name;
        property.vertex_indices =
            elements.back().name == "face" && (name == "vertex_indices" || name == "vertex_index");
        if (property.count_size == 0 || property.size == 0 || !property.integer_count) {
          throw fail("bad list types '" + printable(count_type) + " " + printable(item_type) + "'");
        }
      } else {
        property.size = plyTypeSize(type);
        if (property.size == 0) throw fail("unknown property type '" + printable(type) + "'");
      }
      elements.back().properties.push_back(property);
    } else {
      throw fail("unknown keyword '" + printable(keyword) + "'");
    }
  }
  if (format.empty()) throw fail("no 'format' line");

  long long triangles = 0;
  auto countFace = [&](const PlyElement& element, long long corners) {
    if (element.name == "face") triangles += std::max(0LL, corners - 2);
  };
  auto claims = [&](const PlyElement& element) {
    const std::string name = printable(element.name);
    return "PLY header claims " + std::to_string(element.count) + " " +
           (element.count == 1 ? name
            : name == "vertex" ? "vertices"
                               : name + "s");
  };
  auto checkTriangles = [&] {
    if (triangles > options.max_triangles) {
      throw InputError(path, "too many triangles: " + std::to_string(triangles) + " (limit " +
                                 std::to_string(options.max_triangles) + ")");
    }
  };
  long long vertex_count = 0;
  for (const PlyElement& element : elements) {
    if (element.name == "vertex") vertex_count = element.count;
    if (element.count > 0 && element.properties.empty()) {
      throw InputError(path, "PLY element '" + printable(element.name) + "' has no properties");
    }
  }

  if (format == "ascii") {
    for (const PlyElement& element : elements) {
      for (long long instance = 0; instance < element.count; ++instance) {
        std::optional<std::string_view> line;
        do {
          line = nextLine();
        } while (line && line->find_first_not_of(" \t\r\f\v") == std::string_view::npos);
        if (!line) {
          throw InputError(
              path, claims(element) + " but the file ends after " + std::to_string(instance));
        }
        std::vector<std::string_view> tokens;
        for (std::string_view rest = *line, word = nextWord(rest); !word.empty();
             word = nextWord(rest)) {
          tokens.push_back(word);
        }
        std::size_t next = 0;
        long long corners = 0;
        auto tooFew = [&] {
          return InputError(path, "line " + std::to_string(line_number) + ": " +
                                      printable(element.name) + " " + std::to_string(instance) +
                                      " has too few values (" + claims(element) + ")");
        };
        for (const PlyProperty& property : element.properties) {
          if (property.count_size == 0) {
            if (next++ >= tokens.size()) throw tooFew();
            continue;
          }
          if (next >= tokens.size()) throw tooFew();
          const std::string_view count = tokens[next++];
          const auto [end, error] =
              std::from_chars(count.data(), count.data() + count.size(), corners);
          if (error != std::errc() || end != count.data() + count.size() || corners < 0) {
            throw InputError(path, "line " + std::to_string(line_number) + ": bad list count '" +
                                       printable(std::string(count)) + "' in " +
                                       printable(element.name) + " " + std::to_string(instance));
          }
          if (static_cast<unsigned long long>(corners) > tokens.size() - next) throw tooFew();
          for (long long k = 0; k < corners; ++k) {
            const std::string_view item = tokens[next++];
            if (!property.vertex_indices) continue;
            long long index = -1;
            std::from_chars(item.data(), item.data() + item.size(), index);
            if (index < 0 || index >= vertex_count) {
              throw InputError(path, "line " + std::to_string(line_number) + ": face " +
                                         std::to_string(instance) + " refers to vertex '" +
                                         printable(std::string(item)) + "' of " +
                                         std::to_string(vertex_count));
            }
          }
        }
        if (next != tokens.size()) {
          throw InputError(
              path, "line " + std::to_string(line_number) + ": " + printable(element.name) + " " +
                        std::to_string(instance) + " has " + std::to_string(tokens.size()) +
                        " values, expected " + std::to_string(next) + " (" + claims(element) + ")");
        }
        countFace(element, corners);
      }
    }
    checkTriangles();
    for (std::optional<std::string_view> line = nextLine(); line; line = nextLine()) {
      if (line->find_first_not_of(" \t\r\f\v") != std::string_view::npos) {
        throw InputError(path, "line " + std::to_string(line_number) +
                                   ": data after the last element (the header's counts are too "
                                   "low)");
      }
    }
    return {};
  }

  const bool swap = format == "binary_big_endian";
  auto readCount = [&](std::size_t offset, int bytes) -> long long {
    unsigned char b[4] = {0, 0, 0, 0};
    std::memcpy(b, data.data() + offset, static_cast<std::size_t>(bytes));
    if (swap) std::reverse(b, b + bytes);
    switch (bytes) {
      case 1:
        return b[0];
      case 2:
        return b[0] | (b[1] << 8);
      default:
        return static_cast<long long>(b[0] | (b[1] << 8) | (b[2] << 16)) |
               (static_cast<long long>(b[3]) << 24);
    }
  };
  std::size_t offset = at;
  for (const PlyElement& element : elements) {
    for (long long instance = 0; instance < element.count; ++instance) {
      long long corners = 0;
      for (const PlyProperty& property : element.properties) {
        std::uintmax_t bytes = static_cast<std::uintmax_t>(property.size);
        if (property.count_size > 0) {
          if (offset + static_cast<std::size_t>(property.count_size) > data.size()) {
            bytes = SIZE_MAX;  // not even the count is there
          } else {
            corners = readCount(offset, property.count_size);
            bytes =
                static_cast<std::uintmax_t>(property.count_size) +
                static_cast<std::uintmax_t>(corners) * static_cast<std::uintmax_t>(property.size);
          }
        }
        if (bytes > data.size() - offset) {
          throw InputError(path, "truncated binary PLY: " + claims(element) +
                                     " but the file ends in " + printable(element.name) + " " +
                                     std::to_string(instance));
        }
        if (property.vertex_indices && corners < 3) {
          // Writers put lines in an "edge" element: a shorter face is what misaligned data
          // looks like.
          throw InputError(path, "binary PLY face " + std::to_string(instance) + " has " +
                                     std::to_string(corners) +
                                     " corners (a wrong count in the header misaligns the data)");
        }
        if (property.vertex_indices && property.size <= 4) {
          for (long long k = 0; k < corners; ++k) {
            const std::size_t item =
                offset + static_cast<std::size_t>(property.count_size + k * property.size);
            long long index = readCount(item, property.size);
            if (property.signed_items) {
              const long long half = 1LL << (8 * property.size - 1);
              if (index >= half) index -= 2 * half;
            }
            if (index < 0 || index >= vertex_count) {
              throw InputError(path, "binary PLY face " + std::to_string(instance) +
                                         " refers to vertex " + std::to_string(index) + " of " +
                                         std::to_string(vertex_count) +
                                         " (a wrong count in the header misaligns the data)");
            }
          }
        }
        offset += static_cast<std::size_t>(bytes);
      }
      countFace(element, corners);
    }
  }
  checkTriangles();
  if (offset < size) {
    throw InputError(path, "binary PLY has " + std::to_string(size - offset) +
                               " bytes after its last element (the header's counts are too low)");
  }
  return {};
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

struct SceneCounts {
  long vertices = 0;
  long faces = 0;
  long polygons = 0;
  long points_and_lines = 0;
  long triangles = 0;  // after triangulation
  long meshes = 0;     // mesh instances merged
};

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

// ---------------------------------------------------------------------------------------------
// OBJ is read here rather than by assimp: assimp keeps one vertex per face corner and a few
// vectors per face, touching some 15 times the file's size in fresh memory (150 ms of page
// faults for a 70k-triangle scan in a fresh process, six times its parse), and it cannot say
// which line is wrong. This reader keeps the file's own vertex list and reports line numbers.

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

// A coordinate; out-of-range values become +-Inf or 0 as strtod makes them.
std::optional<double> parseCoordinate(std::string_view word) {
  if (!word.empty() && word[0] == '+') word.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (end != word.data() + word.size() || word.empty()) return std::nullopt;
  if (error == std::errc::result_out_of_range)
    return std::strtod(std::string(word).c_str(), nullptr);
  if (error != std::errc()) return std::nullopt;
  return value;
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

// Binary STL is read here rather than by assimp, which keeps every facet's normal and three
// corners in fresh memory (about 500 MB for two million facets, twice the time): corners at
// bit-identical positions are merged while reading, as cleanMesh's exact pass would merge them
// (float to double is exact and one-to-one), so only the distinct positions are kept.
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

}  // namespace

LoadedMesh readMeshFile(const std::string& path, const LoadOptions& options) {
  validateOptions(options);
  const std::uintmax_t size = checkReadable(path);

  LoadedMesh loaded;
  LoadReport& report = loaded.report;
  std::string extension = fs::path(path).extension().string();
  report.format = lowerCase(extension.empty() ? extension : extension.substr(1));

  // OBJ and binary STL have readers of their own (see readObj, readBinaryStl); STL, OFF and PLY
  // are checked before assimp reads them.
  long merged_corners = 0;
  auto [mesh, counts] = [&]() -> std::pair<TriangleMesh, SceneCounts> {
    if (report.format == "obj") return readObj(path, options, report);
    AssimpInput input;
    if (report.format == "stl") input = checkStl(path, size, options, report);
    if (input.binary_stl_facets)
      return readBinaryStl(path, *input.binary_stl_facets, merged_corners);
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
  return loaded;
}

}  // namespace dk
