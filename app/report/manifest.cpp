#include "app/report/manifest.h"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "core/util/errors.h"

namespace dk {

namespace fs = std::filesystem;

namespace {

std::string trimmed(const std::string& line) {
  const char* space = " \t\r\n\v\f";
  const size_t first = line.find_first_not_of(space);
  if (first == std::string::npos) return {};
  return line.substr(first, line.find_last_not_of(space) - first + 1);
}

std::vector<std::string> meshesInFolder(const fs::path& folder) {
  std::error_code error;
  std::vector<std::string> names;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (isMeshFileName(name) && it->is_regular_file(error)) names.push_back(name);
  }
  if (error) throw InputError(folder.string(), "cannot list the folder: " + error.message());
  std::sort(names.begin(), names.end());
  std::vector<std::string> paths;
  for (const std::string& name : names) paths.push_back((folder / name).string());
  return paths;
}

std::vector<std::string> meshesInList(const fs::path& manifest) {
  std::ifstream in(manifest, std::ios::binary);
  if (!in) throw InputError(manifest.string(), "cannot open the manifest");
  const fs::path base = manifest.parent_path();
  std::vector<std::string> paths;
  std::string line;
  while (std::getline(in, line)) {
    const std::string entry = trimmed(line);
    if (entry.empty() || entry.front() == '#') continue;
    const fs::path path(entry);
    paths.push_back(path.is_absolute() || base.empty() ? path.string() : (base / path).string());
  }
  if (in.bad()) throw InputError(manifest.string(), "read error");
  return paths;
}

}  // namespace

bool isMeshFileName(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0) return false;
  std::string extension = name.substr(dot + 1);
  for (char& c : extension)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  static const char* const kExtensions[] = {"obj", "stl", "ply", "off", "gltf",
                                            "glb", "3ds", "dae", "fbx"};
  return std::find(std::begin(kExtensions), std::end(kExtensions), extension) !=
         std::end(kExtensions);
}

std::vector<std::string> readManifest(const fs::path& manifest) {
  std::error_code error;
  const fs::file_status status = fs::status(manifest, error);
  if (!fs::exists(status)) throw InputError(manifest.string(), "no such file or folder");
  const std::vector<std::string> paths =
      fs::is_directory(status) ? meshesInFolder(manifest) : meshesInList(manifest);
  if (paths.empty()) throw InputError(manifest.string(), "lists no mesh");
  return paths;
}

Shard parseShard(const std::string& text) {
  const size_t slash = text.find('/');
  auto number = [](const std::string& digits, int& value) {
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      return false;
    value = std::stoi(digits);
    return true;
  };
  Shard shard;
  if (slash == std::string::npos || !number(text.substr(0, slash), shard.index) ||
      !number(text.substr(slash + 1), shard.count) || shard.count < 1 || shard.index >= shard.count)
    throw OptionError("batch.shard", ": expected i/N with 0 <= i < N, got '" + text + "'");
  return shard;
}

std::vector<size_t> shardPositions(size_t total, const Shard& shard) {
  std::vector<size_t> positions;
  for (size_t p = static_cast<size_t>(shard.index); p < total; p += shard.count)
    positions.push_back(p);
  return positions;
}

}  // namespace dk
