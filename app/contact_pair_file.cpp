#include "app/contact_pair_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"

namespace dk {

namespace {

const char* const kHeader[6] = {"px", "py", "pz", "qx", "qy", "qz"};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
    cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// strtod on the whole cell, in the C locale's number syntax; rejects "", "1x", "nan", "inf".
bool parseNumber(const std::string& cell, double* value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE && std::isfinite(*value);
}

void checkPair(const std::string& path, const std::string& where, const ContactPoints& c) {
  if (c.p_input == c.q_input) throw InputError(path, where + "the two contacts coincide");
}

ContactPairFile readCsv(const std::string& path, const std::string& text) {
  ContactPairFile file;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool header = false;
  size_t columns = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where = "line " + std::to_string(line_number) + ": ";
    if (!header) {
      bool ok = cells.size() >= 6;
      for (int k = 0; ok && k < 6; ++k) ok = cells[k] == kHeader[k];
      if (!ok) throw InputError(path, where + "the header must start px,py,pz,qx,qy,qz");
      for (size_t k = 6; k < cells.size(); ++k) file.extra_columns.push_back(cells[k]);
      columns = cells.size();
      header = true;
      continue;
    }
    if (cells.size() != columns)
      throw InputError(path, where + "expected " + std::to_string(columns) + " values, got " +
                                 std::to_string(cells.size()));
    std::vector<double> values(columns);
    for (size_t k = 0; k < columns; ++k)
      if (!parseNumber(cells[k], &values[k]))
        throw InputError(path, where + "'" + cells[k] + "' is not a finite number");
    ContactPoints c;
    c.p_input = {values[0], values[1], values[2]};
    c.q_input = {values[3], values[4], values[5]};
    checkPair(path, where, c);
    file.pairs.push_back(c);
    file.extra.emplace_back(values.begin() + 6, values.end());
  }
  if (!header) throw InputError(path, "empty: no px,py,pz,qx,qy,qz header");
  return file;
}

Eigen::Vector3d point3(const std::string& path, const std::string& where, const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3)
    throw InputError(path, where + "a point must be an array of 3 numbers");
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number() || !std::isfinite(j[k].get<double>()))
      throw InputError(path, where + "a point must be an array of 3 finite numbers");
    p[k] = j[k].get<double>();
  }
  return p;
}

ContactPairFile readJson(const std::string& path, const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(path, "not valid JSON");
  if (!j.is_object() || !j.contains("pairs") || !j["pairs"].is_array())
    throw InputError(path, "expected {\"pairs\": [{\"p\": [x, y, z], \"q\": [x, y, z]}, ...]}");
  ContactPairFile file;
  for (size_t i = 0; i < j["pairs"].size(); ++i) {
    const nlohmann::json& e = j["pairs"][i];
    const std::string where = "pairs[" + std::to_string(i) + "]: ";
    if (!e.is_object() || !e.contains("p") || !e.contains("q"))
      throw InputError(path, where + "needs \"p\" and \"q\"");
    ContactPoints c{point3(path, where, e["p"]), point3(path, where, e["q"])};
    checkPair(path, where, c);
    file.pairs.push_back(c);
    file.extra.emplace_back();
  }
  return file;
}

}  // namespace

ContactPairFile readContactPairs(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the pair file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "cannot read the pair file");
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  ContactPairFile file = json ? readJson(path, text) : readCsv(path, text);
  if (file.pairs.empty()) throw InputError(path, "no contact pairs");
  return file;
}

std::string contactPairsCsv(const ContactPairFile& file) {
  std::string out = "px,py,pz,qx,qy,qz";
  for (const std::string& c : file.extra_columns) out += "," + c;
  out += "\n";
  char buffer[32];
  for (size_t i = 0; i < file.pairs.size(); ++i) {
    const ContactPoints& c = file.pairs[i];
    std::vector<double> row = {c.p_input.x(), c.p_input.y(), c.p_input.z(),
                               c.q_input.x(), c.q_input.y(), c.q_input.z()};
    if (i < file.extra.size()) row.insert(row.end(), file.extra[i].begin(), file.extra[i].end());
    for (size_t k = 0; k < row.size(); ++k) {
      std::snprintf(buffer, sizeof buffer, "%.17g", row[k]);
      out += (k ? "," : "") + std::string(buffer);
    }
    out += "\n";
  }
  return out;
}

}  // namespace dk
