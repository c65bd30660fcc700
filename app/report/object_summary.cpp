#include "app/report/object_summary.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <system_error>

namespace dk {

namespace fs = std::filesystem;

namespace {

const char* const kObjectFiles[] = {"thumb.png",     "overview.png",  "sheet.png",
                                    "index.html",    "turntable.mp4", "turntable.webp",
                                    "analysis.json", "model.ply"};

// File names in FOLDER/sub matching `pattern`, as "sub/name", in the order of their numbers.
std::vector<std::string> listImages(const fs::path& folder, const std::string& sub,
                                    const std::regex& pattern) {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(folder / sub, error), end; !error && it != end;
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (std::regex_match(name, pattern)) names.push_back(name);
  }
  // By the number in the name (NN-name, rank-NN), so that rank-100 follows rank-99.
  auto number = [](const std::string& name) {
    const size_t first = name.find_first_of("0123456789");
    return first == std::string::npos ? 0L : std::strtol(name.c_str() + first, nullptr, 10);
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    const long na = number(a), nb = number(b);
    return na != nb ? na < nb : a < b;
  });
  for (std::string& name : names) name = sub + "/" + name;
  return names;
}

void readAnalysis(const fs::path& path, ObjectSummary& s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return;
  try {
    s.kernels = static_cast<int>(j.at("direction_kernels").size());
    const nlohmann::json& grasps = j.at("grasps");
    if (!grasps.empty()) s.best_quality = grasps.front().at("quality").get<double>();
    const nlohmann::json& fit = j.at("model").at("fit");
    s.fit_node_max = fit.at("max_distance").get<double>();
    s.fit_coverage_max = fit.at("coverage_max_distance").get<double>();
    for (const nlohmann::json& w : j.at("input").at("warnings"))
      s.warnings.push_back(w.get<std::string>());
    s.analysed = true;
  } catch (const nlohmann::json::exception&) {
    s.analysed = false;  // not the schema we know: show the object without figures
  }
}

}  // namespace

bool ObjectSummary::has(const std::string& relative) const {
  return std::find(files.begin(), files.end(), relative) != files.end();
}

ObjectSummary summarizeObjectFolder(const fs::path& folder, const ObjectStatus& status) {
  ObjectSummary s;
  s.name = folder.filename().string();
  s.folder = folder;
  s.status = status;
  std::error_code error;
  for (const char* file : kObjectFiles)
    if (fs::is_regular_file(folder / file, error)) s.files.push_back(file);
  if (s.has("analysis.json")) readAnalysis(folder / "analysis.json", s);
  s.panels = listImages(folder, "panels", std::regex("[0-9]+-[A-Za-z0-9-]+\\.png"));
  s.candidates = listImages(folder, "candidates", std::regex("rank-[0-9]+\\.png"));
  return s;
}

std::vector<ObjectSummary> readObjectFolders(const fs::path& dir) {
  std::vector<fs::path> folders;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error))
    if (it->is_directory(error) && fs::is_regular_file(it->path() / kObjectStatusFile, error))
      folders.push_back(it->path());
  std::sort(folders.begin(), folders.end());
  std::vector<ObjectSummary> objects;
  for (const fs::path& folder : folders)
    if (const std::optional<ObjectStatus> status = readObjectStatus(folder))
      objects.push_back(summarizeObjectFolder(folder, *status));
  return objects;
}

}  // namespace dk
