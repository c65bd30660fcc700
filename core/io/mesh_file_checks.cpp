#include "core/io/mesh_file_checks.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/io/mesh_file_reading.h"
#include "core/util/errors.h"

namespace dk::mesh_io {

namespace {

constexpr std::size_t kTextProbeBytes = 512;
constexpr int kAssimpOffMaxPolygon = 9;  // assimp's OFF reader drops larger faces silently
// After a binary STL's last facet: fewer bytes than a facet are ignored whatever they are, and
// up to this many zero bytes (padding to a block); anything else means the file is no STL.
constexpr std::uintmax_t kMaxZeroPadding = 1 << 20;

bool isText(const std::string& head) {
  return std::none_of(head.begin(), head.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u == 0 || (u < 32 && !std::isspace(u)) || u == 127;
  });
}

// The first blank-separated word of `text` after `from`, lower case.
std::string firstWord(const std::string& text, std::size_t from = 0) {
  const std::size_t begin = text.find_first_not_of(" \t\r\n\f\v", from);
  if (begin == std::string::npos) return "";
  const std::size_t end = text.find_first_of(" \t\r\n\f\v", begin);
  return lowerCase(text.substr(begin, end == std::string::npos ? end : end - begin));
}

// Whether a file whose size does not fit its binary header is meant as ASCII STL: its first word
// is `solid`, and either its first bytes are text or its second line starts a facet or ends the
// solid (an ASCII STL with a stray binary byte; a binary STL whose header starts with "solid"
// goes on with binary data instead).
bool isAsciiStl(const std::string& head) {
  if (firstWord(head) != "solid") return false;
  if (isText(head)) return true;
  const std::size_t newline = head.find('\n');
  if (newline == std::string::npos) return false;
  const std::string second = firstWord(head, newline + 1);
  return second == "facet" || second == "endsolid";
}

// Bytes after the last of a binary STL's `count` facets: fewer than a facet's 50 are ignored
// (with a warning), and zero bytes up to kMaxZeroPadding; anything else means that the file is
// not an STL (an executable renamed .stl, say) or that its count is wrong.
void checkBinaryStlTail(const std::string& path, std::uintmax_t size, std::uint32_t count,
                        LoadReport& report) {
  const std::uintmax_t end = kBinaryStlHeader + kBinaryStlFacet * std::uintmax_t{count};
  const std::uintmax_t extra = size - end;
  bool zeros = false;
  if (extra >= kBinaryStlFacet && extra <= kMaxZeroPadding) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw InputError(path, "cannot be opened for reading");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
    std::vector<char> tail(static_cast<std::size_t>(extra));
    if (std::fseek(file, static_cast<long>(end), SEEK_SET) != 0 ||
        std::fread(tail.data(), 1, tail.size(), file) != tail.size()) {
      throw InputError(path, "read error");
    }
    zeros = std::all_of(tail.begin(), tail.end(), [](char c) { return c == 0; });
  }
  if (extra >= kBinaryStlFacet && !zeros) {
    throw InputError(path, "not an STL file: its binary header claims " +
                               plural(count, "triangle", "triangles") + " (" + std::to_string(end) +
                               " bytes) but " + std::to_string(extra) +
                               " more bytes follow (only zeros, or fewer than 50 bytes, may)");
  }
  report.warnings.push_back("binary STL has " + std::to_string(extra) +
                            (zeros ? " zero bytes" : " bytes") +
                            " after its last triangle (ignored)");
}

}  // namespace

// assimp tells binary from ASCII STL by whether the header's triangle count matches the file
// size; when the count lies it reports "failed to determine STL storage representation", or,
// if the 80-byte header starts with "solid", reads the binary as an empty ASCII STL. Checking
// here lets the message say what is wrong; both kinds then have readers of their own.
AssimpInput checkStl(const std::string& path, std::uintmax_t size, const LoadOptions& options,
                     LoadReport& report) {
  const std::string head = readFile(path, std::max(kTextProbeBytes, kBinaryStlHeader));
  std::uint32_t count = 0;
  if (head.size() >= kBinaryStlHeader) std::memcpy(&count, head.data() + 80, sizeof count);
  const std::uintmax_t expected = kBinaryStlHeader + kBinaryStlFacet * std::uintmax_t{count};
  const bool exact_binary = head.size() >= kBinaryStlHeader && expected == size;

  if (!exact_binary) {
    if (isAsciiStl(head)) {
      AssimpInput ascii;
      ascii.ascii_stl = true;
      return ascii;
    }
    if (isText(head))
      throw InputError(path, "not an STL file: text that does not start with 'solid'");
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
  if (!exact_binary) checkBinaryStlTail(path, size, count, report);
  AssimpInput binary;
  binary.binary_stl_facets = count;
  return binary;
}

namespace {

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

// What an OFF header says.
struct OffHeader {
  bool homogeneous = false;  // 4OFF: a fourth coordinate divides the other three
  long vertex_count = 0;
  long face_count = 0;
};

// Whether the keyword (such as "STCNOFF", "4OFF") declares homogeneous coordinates; throws for
// a keyword that is not an OFF one or asks for other than 3 dimensions.
bool isHomogeneousOff(const std::string& path, const std::string& keyword) {
  const std::size_t off_at = keyword.size() - 3;
  std::string rest = keyword.substr(0, off_at);
  bool homogeneous = false;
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
  return homogeneous;
}

// The keyword, if any, and the counts, which may share its line or follow on the next lines;
// `lines` is left at the last line of the header.
OffHeader readOffHeader(const std::string& path, ContentLines& lines) {
  std::string line;
  if (!lines.next(line)) throw InputError(path, "not an OFF file: only comments and blank lines");

  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  OffHeader out;
  const std::size_t off_at = keyword.size() >= 3 ? keyword.size() - 3 : 0;
  if (keyword.size() >= 3 && keyword.compare(off_at, 3, "OFF") == 0) {
    out.homogeneous = isHomogeneousOff(path, keyword);
  } else if (keyword.empty() || !std::isdigit(static_cast<unsigned char>(keyword[0]))) {
    throw InputError(path, "not an OFF file: the first word is '" + printable(keyword) + "'");
  } else {
    header.str(line);  // no keyword: the counts start the file
    header.clear();
  }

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
  out.vertex_count = counts[0];
  out.face_count = counts[1];
  return out;
}

// Refuses a file without faces, or one over the limits, before any of its data is read.
void checkOffCounts(const std::string& path, const OffHeader& header, const LoadOptions& options) {
  const long vertex_count = header.vertex_count;
  const long face_count = header.face_count;
  if (vertex_count == 0 || face_count == 0) throw InputError(path, "OFF file holds no faces");
  if (vertex_count > INT_MAX / 3 || face_count > options.max_triangles) {
    throw InputError(path, "too many faces: " + std::to_string(face_count) + " faces and " +
                               std::to_string(vertex_count) + " vertices (limit " +
                               std::to_string(options.max_triangles) + " triangles)");
  }
  if (vertex_count > vertexLimit(options)) throw tooManyVertices(path, vertex_count, options);
}

// The data lines after an OFF header, one vertex or face at a time.
class OffDataLines {
 public:
  OffDataLines(const std::string& path, const OffHeader& header, ContentLines& lines)
      : path_(path), header_(header), lines_(lines), header_lines_(lines.taken()) {}

  /// The next data line; throws when the file ends before the header's counts are met.
  const std::string& next() {
    if (!lines_.next(line_)) {
      throw InputError(path_, "OFF header claims " + std::to_string(header_.vertex_count) +
                                  " vertices and " + std::to_string(header_.face_count) +
                                  " faces but the file holds " +
                                  std::to_string(lines_.taken() - header_lines_) + " data lines");
    }
    return line_;
  }
  long number() const { return lines_.number(); }  ///< 1-based number of the line last returned

 private:
  const std::string& path_;
  const OffHeader& header_;
  ContentLines& lines_;
  long header_lines_;
  std::string line_;
};

// Copies the vertices to `out`, divided by their fourth coordinate in a homogeneous OFF.
void copyOffVertices(const std::string& path, const OffHeader& header, OffDataLines& data,
                     std::ostream& out) {
  for (long i = 0; i < header.vertex_count; ++i) {
    const std::string& line = data.next();
    const long number = data.number();
    const char* cursor = line.c_str();
    double x[4] = {0.0, 0.0, 0.0, 1.0};
    for (int k = 0; k < (header.homogeneous ? 4 : 3); ++k) {
      char* end = nullptr;
      x[k] = std::strtod(cursor, &end);
      if (end == cursor) {
        throw InputError(path, "vertex " + std::to_string(i) + " (line " + std::to_string(number) +
                                   "): expected " + (header.homogeneous ? "4" : "3") +
                                   " coordinates");
      }
      cursor = end;
    }
    out << x[0] / x[3] << ' ' << x[1] / x[3] << ' ' << x[2] / x[3] << '\n';
  }
}

// Copies the faces to `out`, each checked for a polygon assimp reads and indices in range;
// returns the number of triangles they make.
long copyOffFaces(const std::string& path, const OffHeader& header, OffDataLines& data,
                  std::ostream& out) {
  long triangles = 0;
  for (long f = 0; f < header.face_count; ++f) {
    std::istringstream face(data.next());
    const long number = data.number();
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
      if (!(face >> index) || index < 0 || index >= header.vertex_count) {
        throw InputError(path, "face " + std::to_string(f) + " (line " + std::to_string(number) +
                                   "): missing or out-of-range vertex index");
      }
      out << ' ' << index;
    }
    out << '\n';
    triangles += std::max(0L, n - 2);
  }
  return triangles;
}

}  // namespace

// assimp's OFF reader takes comment lines inside the face list for faces and drops as many real
// faces from the end (CGAL writes such comments), clamps out-of-range indices and skips
// polygons of more than 9 vertices. So the file is checked here and handed to assimp as a
// plain OFF without comments.
AssimpInput checkOff(const std::string& path, const LoadOptions& options) {
  const std::string text = readFile(path);
  ContentLines lines(text);
  const OffHeader header = readOffHeader(path, lines);
  checkOffCounts(path, header, options);
  OffDataLines data(path, header, lines);
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << header.vertex_count << ' ' << header.face_count << " 0\n";
  copyOffVertices(path, header, data, out);
  const long triangles = copyOffFaces(path, header, data, out);
  if (triangles > options.max_triangles) {
    throw InputError(path, "too many triangles: " + std::to_string(triangles) + " (limit " +
                               std::to_string(options.max_triangles) + ")");
  }
  return {std::move(out).str(), "off", std::nullopt};
}

}  // namespace dk::mesh_io
