#include "app/files/eval_dataset.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "app/files/contact_pairs_file.h"
#include "core/util/errors.h"

namespace dk {

namespace fs = std::filesystem;

EvalDataset readEvalDataset(const std::string& dataset) {
  EvalDataset d;
  std::error_code ec;
  d.manifest_path =
      fs::is_directory(dataset, ec) ? (fs::path(dataset) / "dataset.json").string() : dataset;
  const std::string& path = d.manifest_path;
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path, ec)) throw InputError(path, "cannot open the dataset manifest");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(path, "not valid JSON");
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array() || j["objects"].empty())
    throw InputError(path, "expected {\"objects\": [{\"mesh\": ..., \"pairs\": ...}, ...]}");

  const fs::path base = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() || base.empty() ? p : (base / p).string();
  };
  for (size_t i = 0; i < j["objects"].size(); ++i) {
    const nlohmann::json& e = j["objects"][i];
    const std::string where = "objects[" + std::to_string(i) + "]: ";
    if (!e.is_object() || !e.contains("mesh") || !e["mesh"].is_string() || !e.contains("pairs") ||
        !e["pairs"].is_string())
      throw InputError(path, where + "needs string fields \"mesh\" and \"pairs\"");
    if (e.contains("name") && !e["name"].is_string())
      throw InputError(path, where + "\"name\" must be a string");
    EvalObject o;
    o.mesh_path = resolve(e["mesh"].get<std::string>());
    o.pairs_path = resolve(e["pairs"].get<std::string>());
    o.name =
        e.contains("name") ? e["name"].get<std::string>() : fs::path(o.mesh_path).stem().string();
    if (!fs::is_regular_file(o.mesh_path, ec)) throw InputError(o.mesh_path, "no such mesh file");
    o.truth = readContactPairs(o.pairs_path);
    if (o.truth.empty()) throw InputError(o.pairs_path, "no contact pairs");
    for (const ContactPair& c : o.truth)
      if (c.p == c.q)
        throw InputError(o.pairs_path,
                         "line " + std::to_string(c.line) + ": the two contacts coincide");
    d.objects.push_back(std::move(o));
  }
  return d;
}

}  // namespace dk
