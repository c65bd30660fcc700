#include "core/io/mesh_file_checks.h"

#include <algorithm>
#include <cctype>
#include <charconv>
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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace dk::mesh_io
