#include "core/io/mesh_file_reading.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace dk::mesh_io {

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string plural(long n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string printable(const std::string& text, std::size_t max_length) {
  std::string out;
  for (char c : text.substr(0, max_length)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 32 && u < 127) ? c : '?';
  }
  return out;
}

bool isLineSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

bool isBinaryByte(unsigned char c) {
  return (c < 32 && c != '\t' && c != '\n' && c != '\v' && c != '\f' && c != '\r') || c == 127;
}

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

std::string_view nextWord(std::string_view& line) {
  std::size_t begin = 0;
  while (begin < line.size() && isLineSpace(line[begin])) ++begin;
  std::size_t end = begin;
  while (end < line.size() && !isLineSpace(line[end])) ++end;
  const std::string_view word = line.substr(begin, end - begin);
  line.remove_prefix(end);
  return word;
}

long vertexLimit(const LoadOptions& options) { return 3 * options.max_triangles; }

InputError tooManyVertices(const std::string& path, long long vertices,
                           const LoadOptions& options) {
  return InputError(path, "too many vertices: " + std::to_string(vertices) + " (limit " +
                              std::to_string(vertexLimit(options)) +
                              ", three per triangle of the triangle limit)");
}

std::string readFile(const std::string& path, std::size_t max_bytes) {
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

}  // namespace dk::mesh_io
