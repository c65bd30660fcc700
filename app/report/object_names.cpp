#include "app/report/object_names.h"

#include <filesystem>
#include <set>

namespace dk {

namespace {

constexpr size_t kMaxNameBytes = 80;

std::string safeStem(const std::string& mesh_path) {
  std::string out;
  for (const unsigned char c : std::filesystem::path(mesh_path).stem().string()) {
    const bool safe = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    out += safe ? static_cast<char>(c) : '_';
    if (out.size() == kMaxNameBytes) break;
  }
  return out.empty() ? "mesh" : out;
}

std::string lowerCase(std::string text) {
  for (char& c : text)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return text;
}

}  // namespace

std::vector<std::string> objectFolderNames(const std::vector<std::string>& mesh_paths) {
  std::vector<std::string> names;
  std::set<std::string> taken;  // lower case
  for (const std::string& path : mesh_paths) {
    const std::string stem = safeStem(path);
    std::string name = stem;
    for (int suffix = 2; taken.count(lowerCase(name)); ++suffix)
      name = stem + "-" + std::to_string(suffix);
    taken.insert(lowerCase(name));
    names.push_back(name);
  }
  return names;
}

}  // namespace dk
