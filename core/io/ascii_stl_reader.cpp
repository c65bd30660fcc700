#include "core/io/ascii_stl_reader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/mesh/first_occurrence_numbering.h"
#include "core/util/errors.h"

namespace dk::mesh_io {

namespace {

constexpr std::size_t kReadChunk = 256 * 1024;
constexpr std::size_t kLongestWord = 512;  // no keyword or number is longer: a longer one is cut

bool isStlBlank(char c) { return c == '\n' || isLineSpace(c); }

bool isKeyword(std::string_view word, std::string_view keyword) {
  return word.size() == keyword.size() &&
         std::equal(word.begin(), word.end(), keyword.begin(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == b;
         });
}

// The blank-separated words of a file, read in chunks, and the line each word is on.
class StlWords {
 public:
  explicit StlWords(const std::string& path)
      : path_(path), file_(std::fopen(path.c_str(), "rb"), &std::fclose) {
    if (file_ == nullptr) throw InputError(path, "cannot be opened for reading");
    buffer_.resize(kReadChunk + kLongestWord);
  }

  /// The next word, valid until the next call; empty at the end of the file.
  std::string_view next() {
    for (;; ++at_) {
      if (at_ == end_ && !refill()) return {};
      if (!isStlBlank(buffer_[at_])) break;
      if (buffer_[at_] == '\n') ++line_;
    }
    word_line_ = line_;
    std::size_t end = at_;
    for (;;) {
      while (end < end_ && !isStlBlank(buffer_[end]) && end - at_ < kLongestWord) ++end;
      if (end < end_ || end - at_ == kLongestWord) break;
      const std::size_t length = end - at_;  // the word reaches the end of the buffer
      const bool more = refill();
      end = at_ + length;
      if (!more) break;
    }
    const std::string_view word(buffer_.data() + at_, end - at_);
    at_ = end;
    return word;
  }

  /// Drops the rest of the line of the last word (a solid's name).
  void skipLine() {
    for (;;) {
      if (at_ == end_ && !refill()) return;
      const void* newline = std::memchr(buffer_.data() + at_, '\n', end_ - at_);
      if (newline != nullptr) {
        at_ = static_cast<std::size_t>(static_cast<const char*>(newline) - buffer_.data()) + 1;
        ++line_;
        return;
      }
      at_ = end_;
    }
  }

  /// The 1-based number of the line of the last word returned (at the end of the file too).
  long line() const { return word_line_; }

 private:
  // Moves what is left to the front and reads more after it; false at the end of the file.
  bool refill() {
    const std::size_t kept = end_ - at_;
    std::memmove(buffer_.data(), buffer_.data() + at_, kept);
    at_ = 0;
    end_ = kept;
    const std::size_t got =
        std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
    if (std::ferror(file_.get())) throw InputError(path_, "read error");
    end_ += got;
    return got > 0;
  }

  const std::string& path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::vector<char> buffer_;
  std::size_t at_ = 0;
  std::size_t end_ = 0;
  long line_ = 1;
  long word_line_ = 1;
};

using Corner = std::array<double, 3>;


// solid name
//   facet normal nx ny nz      ("normal nx ny nz" may be missing)
//     outer loop
//       vertex x y z           (three times)
//     endloop
//   endfacet                   (any number of facets)
// endsolid name                (any number of solids)
class AsciiStlParser {
 public:
  AsciiStlParser(const std::string& path, const LoadOptions& options)
      : path_(path), options_(options), words_(path), numbering_(1024, PositionHash<double>{}) {}

  std::pair<TriangleMesh, SceneCounts> read(LoadReport& report, long& merged_corners) {
    for (std::string_view word = words_.next(); !word.empty(); word = words_.next()) {
      if (!isKeyword(word, "solid")) fail(expected("'solid'", word));
      words_.skipLine();
      ++solids_;
      if (!readSolid()) {
        report.warnings.push_back("ASCII STL ends without 'endsolid' (line " +
                                  std::to_string(words_.line()) + "): truncated after a facet?");
        break;
      }
    }
    TriangleMesh mesh;
    const std::vector<Corner>& corners = numbering_.keys();
    mesh.vertices.resize(static_cast<Eigen::Index>(corners.size()), 3);
    for (std::size_t k = 0; k < corners.size(); ++k) {
      mesh.vertices.row(static_cast<Eigen::Index>(k)) << corners[k][0], corners[k][1],
          corners[k][2];
    }
    const auto stored = static_cast<Eigen::Index>(corner_numbers_.size() / 3);
    mesh.triangles.resize(stored, 3);
    for (Eigen::Index f = 0; f < stored; ++f) {
      for (int k = 0; k < 3; ++k) mesh.triangles(f, k) = corner_numbers_[3 * f + k];
    }
    merged_corners = 3L * stored - static_cast<long>(corners.size());
    SceneCounts counts;
    counts.vertices = 3 * facets_;
    counts.faces = facets_;
    counts.triangles = facets_;
    counts.meshes = solids_;
    return {std::move(mesh), counts};
  }

 private:
  // The facets of a solid and its `endsolid`; false when the file ends before that.
  bool readSolid() {
    for (;;) {
      const std::string_view word = words_.next();
      if (word.empty()) return false;
      if (isKeyword(word, "endsolid")) {
        words_.skipLine();
        return true;
      }
      if (!isKeyword(word, "facet")) fail(expected("'facet' or 'endsolid'", word));
      readFacet();
    }
  }

  void readFacet() {
    facet_line_ = words_.line();
    std::string_view word = words_.next();
    if (isKeyword(word, "normal")) {
      for (int k = 0; k < 3; ++k) number("a normal coordinate");
      word = words_.next();
    }
    if (!isKeyword(word, "outer")) fail(expected("'outer loop'", word));
    if (!isKeyword(word = words_.next(), "loop")) fail(expected("'loop'", word));
    std::array<Corner, 3> corners;
    int n = 0;
    while (!isKeyword(word = words_.next(), "endloop")) {
      if (!isKeyword(word, "vertex")) fail(expected("'vertex' or 'endloop'", word));
      if (n == 3) fail(facet() + " has a fourth vertex: STL facets are triangles");
      for (int k = 0; k < 3; ++k) corners[n][k] = number("a vertex coordinate");
      ++n;
    }
    if (n < 3) {
      fail(facet() + " has " + plural(n, "vertex", "vertices") + ": STL facets are triangles");
    }
    if (!isKeyword(word = words_.next(), "endfacet")) fail(expected("'endfacet'", word));
    if (facets_ < options_.max_triangles) {  // beyond the limit: counted, not stored
      for (const Corner& c : corners) corner_numbers_.push_back(numbering_.number(c));
    }
    ++facets_;
  }

  double number(const char* what) {
    const std::string_view word = words_.next();
    const std::optional<double> value = parseCoordinate(word);
    if (!value) fail(expected(what, word));
    return *value;
  }

  std::string facet() const {
    return "facet " + std::to_string(facets_) + " (line " + std::to_string(facet_line_) + ")";
  }

  static std::string expected(const std::string& what, std::string_view found) {
    std::string text = "expected " + what + ", found ";
    if (found.empty()) return text + "the end of the file";
    return text + '\'' + printable(std::string(found)) + '\'';
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_, "ASCII STL line " + std::to_string(words_.line()) + ": " + problem);
  }

  const std::string& path_;
  const LoadOptions& options_;
  StlWords words_;
  FirstOccurrenceNumbering<Corner, PositionHash<double>> numbering_;
  std::vector<int> corner_numbers_;  // three per stored facet
  long facets_ = 0;                  // facets read, stored or not
  long solids_ = 0;
  long facet_line_ = 0;  // where the facet being read starts
};

}  // namespace

std::pair<TriangleMesh, SceneCounts> readAsciiStl(const std::string& path,
                                                  const LoadOptions& options, LoadReport& report,
                                                  long& merged_corners) {
  return AsciiStlParser(path, options).read(report, merged_corners);
}

}  // namespace dk::mesh_io
