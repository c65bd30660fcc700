#include "app/files/csv_fields.h"

#include <charconv>

namespace dk {

std::string_view trimmedField(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> csvFields(std::string_view row) {
  std::vector<std::string_view> out;
  while (true) {
    const size_t comma = row.find(',');
    out.push_back(trimmedField(row.substr(0, comma)));
    if (comma == std::string_view::npos) return out;
    row.remove_prefix(comma + 1);
  }
}

std::optional<double> csvNumber(std::string_view field) {
  if (field.size() > 1 && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size() || field.empty()) return {};
  return value;
}

}  // namespace dk
