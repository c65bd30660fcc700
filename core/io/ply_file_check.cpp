#include "core/io/ply_file_check.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/io/mesh_file_reading.h"
#include "core/util/errors.h"

namespace dk::mesh_io {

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

// A PLY file's lines one at a time, a '\r' before the '\n' cut off, with their numbers; the
// binary data starts where the header's last line ends.
class PlyLines {
 public:
  explicit PlyLines(std::string_view data) : data_(data) {}

  /// The next line; nothing at the end of the data.
  std::optional<std::string_view> next() {
    if (at_ >= data_.size()) return std::nullopt;
    std::size_t end = data_.find('\n', at_);
    if (end == std::string_view::npos) end = data_.size();
    std::string_view line(data_.data() + at_, end - at_);
    at_ = end + 1;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }
  long number() const { return number_; }     ///< 1-based number of the line last returned
  std::size_t offset() const { return at_; }  ///< where the line after it starts

 private:
  std::string_view data_;
  std::size_t at_ = 0;
  long number_ = 0;
};

// What a PLY header says.
struct PlyHeader {
  std::string format;  // "ascii", "binary_little_endian" or "binary_big_endian"
  std::vector<PlyElement> elements;
  long long vertex_count = 0;  // the count of the element "vertex" (the last one so named)
};

InputError plyHeaderError(const std::string& path, const PlyLines& lines,
                          const std::string& problem) {
  return InputError(path,
                    "invalid PLY header (line " + std::to_string(lines.number()) + "): " + problem);
}

// An "element" line after its keyword: the name and the count.
PlyElement readPlyElement(const std::string& path, const PlyLines& lines,
                          std::istringstream& words) {
  PlyElement element;
  std::string count;
  words >> element.name >> count;
  char* end = nullptr;
  element.count = std::strtoll(count.c_str(), &end, 10);
  if (count.empty() || *end != '\0' || element.count < 0) {
    throw plyHeaderError(
        path, lines,
        "bad count '" + printable(count) + "' for element '" + printable(element.name) + "'");
  }
  return element;
}

// A "property" line of `element` after its keyword: a scalar's type, or a list's count and item
// types and its name.
PlyProperty readPlyProperty(const std::string& path, const PlyLines& lines,
                            const PlyElement& element, std::istringstream& words) {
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
        element.name == "face" && (name == "vertex_indices" || name == "vertex_index");
    if (property.count_size == 0 || property.size == 0 || !property.integer_count) {
      throw plyHeaderError(
          path, lines,
          "bad list types '" + printable(count_type) + " " + printable(item_type) + "'");
    }
  } else {
    property.size = plyTypeSize(type);
    if (property.size == 0) {
      throw plyHeaderError(path, lines, "unknown property type '" + printable(type) + "'");
    }
  }
  return property;
}

// The header from the magic line to "end_header"; `lines` is left after it.
PlyHeader readPlyHeader(const std::string& path, PlyLines& lines) {
  const std::optional<std::string_view> magic = lines.next();
  if (!magic || *magic != "ply")
    throw InputError(path, "not a PLY file: it does not start with 'ply'");
  PlyHeader header;
  for (;;) {
    const std::optional<std::string_view> line = lines.next();
    if (!line) throw plyHeaderError(path, lines, "no 'end_header'");
    std::istringstream words{std::string(*line)};
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      // A line without a format word leaves an earlier one standing.
      std::string version;
      words >> header.format >> version;
      const std::string& format = header.format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw plyHeaderError(path, lines, "unknown format '" + printable(format) + "'");
      }
    } else if (keyword == "element") {
      header.elements.push_back(readPlyElement(path, lines, words));
    } else if (keyword == "property") {
      if (header.elements.empty())
        throw plyHeaderError(path, lines, "a property before any element");
      header.elements.back().properties.push_back(
          readPlyProperty(path, lines, header.elements.back(), words));
    } else {
      throw plyHeaderError(path, lines, "unknown keyword '" + printable(keyword) + "'");
    }
  }
  if (header.format.empty()) throw plyHeaderError(path, lines, "no 'format' line");
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") header.vertex_count = element.count;
    if (element.count > 0 && element.properties.empty()) {
      throw InputError(path, "PLY element '" + printable(element.name) + "' has no properties");
    }
  }
  return header;
}

// "PLY header claims N vertices" (or faces, ...), the start of every data-walk message.
std::string plyClaims(const PlyElement& element) {
  const std::string name = printable(element.name);
  return "PLY header claims " + std::to_string(element.count) + " " +
         (element.count == 1 ? name
          : name == "vertex" ? "vertices"
                             : name + "s");
}

// The triangles an instance of `element` makes whose last list has `corners` items: none but
// for a face.
long long plyTriangles(const PlyElement& element, long long corners) {
  return element.name == "face" ? std::max(0LL, corners - 2) : 0;
}

void checkPlyTriangles(const std::string& path, long long triangles, const LoadOptions& options) {
  if (triangles > options.max_triangles) {
    throw InputError(path, "too many triangles: " + std::to_string(triangles) + " (limit " +
                               std::to_string(options.max_triangles) + ")");
  }
}

// Checks one ASCII instance, the tokens of its line, against its element's properties; returns
// the length of its last list (a face's corners).
long long checkAsciiPlyInstance(const std::string& path, long line_number,
                                const std::vector<std::string_view>& tokens,
                                const PlyElement& element, long long instance,
                                long long vertex_count) {
  std::size_t next = 0;
  long long corners = 0;
  auto tooFew = [&] {
    return InputError(path, "line " + std::to_string(line_number) + ": " + printable(element.name) +
                                " " + std::to_string(instance) + " has too few values (" +
                                plyClaims(element) + ")");
  };
  for (const PlyProperty& property : element.properties) {
    if (property.count_size == 0) {
      if (next++ >= tokens.size()) throw tooFew();
      continue;
    }
    if (next >= tokens.size()) throw tooFew();
    const std::string_view count = tokens[next++];
    const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), corners);
    if (error != std::errc() || end != count.data() + count.size() || corners < 0) {
      throw InputError(path, "line " + std::to_string(line_number) + ": bad list count '" +
                                 printable(std::string(count)) + "' in " + printable(element.name) +
                                 " " + std::to_string(instance));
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
    throw InputError(path, "line " + std::to_string(line_number) + ": " + printable(element.name) +
                               " " + std::to_string(instance) + " has " +
                               std::to_string(tokens.size()) + " values, expected " +
                               std::to_string(next) + " (" + plyClaims(element) + ")");
  }
  return corners;
}

// Walks the ASCII data after the header: one non-blank line per element instance, then
// nothing but blank lines.
void checkAsciiPlyData(const std::string& path, const PlyHeader& header, PlyLines& lines,
                       const LoadOptions& options) {
  long long triangles = 0;
  for (const PlyElement& element : header.elements) {
    for (long long instance = 0; instance < element.count; ++instance) {
      std::optional<std::string_view> line;
      do {
        line = lines.next();
      } while (line && line->find_first_not_of(" \t\r\f\v") == std::string_view::npos);
      if (!line) {
        throw InputError(
            path, plyClaims(element) + " but the file ends after " + std::to_string(instance));
      }
      std::vector<std::string_view> tokens;
      for (std::string_view rest = *line, word = nextWord(rest); !word.empty();
           word = nextWord(rest)) {
        tokens.push_back(word);
      }
      const long long corners = checkAsciiPlyInstance(path, lines.number(), tokens, element,
                                                      instance, header.vertex_count);
      triangles += plyTriangles(element, corners);
    }
  }
  checkPlyTriangles(path, triangles, options);
  for (std::optional<std::string_view> line = lines.next(); line; line = lines.next()) {
    if (line->find_first_not_of(" \t\r\f\v") != std::string_view::npos) {
      throw InputError(path, "line " + std::to_string(lines.number()) +
                                 ": data after the last element (the header's counts are too "
                                 "low)");
    }
  }
}

// The unsigned integer of 1, 2 or 4 bytes at `offset`, little-endian unless `swap`.
long long readPlyCount(const std::string& data, std::size_t offset, int bytes, bool swap) {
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
}

// Checks that the `corners` indices of a face's list, whose count is at `offset`, name
// existing vertices.
void checkBinaryPlyIndices(const std::string& path, const std::string& data, bool swap,
                           const PlyProperty& property, std::size_t offset, long long corners,
                           long long instance, long long vertex_count) {
  for (long long k = 0; k < corners; ++k) {
    const std::size_t item =
        offset + static_cast<std::size_t>(property.count_size + k * property.size);
    long long index = readPlyCount(data, item, property.size, swap);
    if (property.signed_items) {
      const long long half = 1LL << (8 * property.size - 1);
      if (index >= half) index -= 2 * half;
    }
    if (index < 0 || index >= vertex_count) {
      throw InputError(path, "binary PLY face " + std::to_string(instance) + " refers to vertex " +
                                 std::to_string(index) + " of " + std::to_string(vertex_count) +
                                 " (a wrong count in the header misaligns the data)");
    }
  }
}

// Walks one binary instance of `element` from `offset`: returns where it ends, and in `corners`
// the length of its last list (a face's corners).
std::size_t walkBinaryPlyInstance(const std::string& path, const std::string& data, bool swap,
                                  const PlyElement& element, long long instance,
                                  long long vertex_count, std::size_t offset, long long& corners) {
  for (const PlyProperty& property : element.properties) {
    std::uintmax_t bytes = static_cast<std::uintmax_t>(property.size);
    if (property.count_size > 0) {
      if (offset + static_cast<std::size_t>(property.count_size) > data.size()) {
        bytes = SIZE_MAX;  // not even the count is there
      } else {
        corners = readPlyCount(data, offset, property.count_size, swap);
        bytes = static_cast<std::uintmax_t>(property.count_size) +
                static_cast<std::uintmax_t>(corners) * static_cast<std::uintmax_t>(property.size);
      }
    }
    if (bytes > data.size() - offset) {
      throw InputError(path, "truncated binary PLY: " + plyClaims(element) +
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
      checkBinaryPlyIndices(path, data, swap, property, offset, corners, instance, vertex_count);
    }
    offset += static_cast<std::size_t>(bytes);
  }
  return offset;
}

// Walks the binary data from `offset`, where the header ends, to the end of a file of `size`
// bytes: each instance the bytes its property types and list counts say, nothing after.
void checkBinaryPlyData(const std::string& path, std::uintmax_t size, const std::string& data,
                        const PlyHeader& header, std::size_t offset, const LoadOptions& options) {
  const bool swap = header.format == "binary_big_endian";
  long long triangles = 0;
  for (const PlyElement& element : header.elements) {
    for (long long instance = 0; instance < element.count; ++instance) {
      long long corners = 0;
      offset = walkBinaryPlyInstance(path, data, swap, element, instance, header.vertex_count,
                                     offset, corners);
      triangles += plyTriangles(element, corners);
    }
  }
  checkPlyTriangles(path, triangles, options);
  if (offset < size) {
    throw InputError(path, "binary PLY has " + std::to_string(size - offset) +
                               " bytes after its last element (the header's counts are too low)");
  }
}

}  // namespace

AssimpInput checkPly(const std::string& path, std::uintmax_t size, const LoadOptions& options) {
  const std::string data = readFile(path);
  PlyLines lines(data);
  const PlyHeader header = readPlyHeader(path, lines);
  if (header.format == "ascii") {
    checkAsciiPlyData(path, header, lines, options);
  } else {
    checkBinaryPlyData(path, size, data, header, lines.offset(), options);
  }
  return {};
}

}  // namespace dk::mesh_io
