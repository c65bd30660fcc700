#include "app/files/contact_pairs_file.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "app/files/csv_fields.h"
#include "core/util/errors.h"

namespace dk {

namespace {

constexpr std::string_view kHeader = "px,py,pz,qx,qy,qz";

[[noreturn]] void fail(const std::string& name, size_t line, const std::string& problem) {
  throw InputError(name, "line " + std::to_string(line) + ": " + problem);
}

std::vector<ContactPair> parseCsv(std::string_view text, const std::string& name) {
  std::vector<ContactPair> pairs;
  size_t line = 0;
  bool header = false;
  while (!text.empty() || !header) {
    const size_t newline = text.find('\n');
    std::string_view row = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++line;
    if (!header) {
      if (row.substr(0, 3) == "\xEF\xBB\xBF") row.remove_prefix(3);  // a UTF-8 byte-order mark
      std::string names;
      for (char c : row)
        if (c != ' ' && c != '\t' && c != '\r') names += c;
      if (names != kHeader) fail(name, line, "the header must be " + std::string(kHeader));
      header = true;
      continue;
    }
    if (trimmedField(row).empty()) continue;
    std::array<double, 6> values{};
    size_t field = 0;
    while (true) {
      const size_t comma = row.find(',');
      const std::string_view cell = trimmedField(row.substr(0, comma));
      if (field == 6) fail(name, line, "more than 6 comma-separated fields");
      const std::optional<double> value = csvNumber(cell);
      if (!value) fail(name, line, "field " + std::to_string(field + 1) + " is not a number");
      if (!std::isfinite(*value))
        fail(name, line, "field " + std::to_string(field + 1) + " is not finite");
      values[field++] = *value;
      if (comma == std::string_view::npos) break;
      row.remove_prefix(comma + 1);
    }
    if (field != 6)
      fail(name, line, "expected 6 numbers (px,py,pz,qx,qy,qz), got " + std::to_string(field));
    pairs.push_back({{values[0], values[1], values[2]},
                     {values[3], values[4], values[5]},
                     static_cast<int>(line)});
  }
  return pairs;
}

// An input iterator over the text that tracks the line of the last character the JSON lexer
// consumed: after a structural token, a string or a literal that is the token itself; after
// a number it is the one character of look-ahead, so the line before it is kept too.
struct LineTracker {
  size_t line = 1;        // line after the characters consumed so far
  size_t token_line = 1;  // line of the last character consumed
};

class LineCountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  LineCountingIterator(const char* at, LineTracker* tracker) : at_(at), tracker_(tracker) {}
  reference operator*() const { return *at_; }
  LineCountingIterator& operator++() {
    tracker_->token_line = tracker_->line;
    if (*at_ == '\n') ++tracker_->line;
    ++at_;
    return *this;
  }
  LineCountingIterator operator++(int) {
    LineCountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const LineCountingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const LineCountingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  LineTracker* tracker_;
};

// Builds the pairs from SAX events, checking the shape as it goes so that a problem is
// reported at the line where it is.
class PairsReader : public nlohmann::json_sax<nlohmann::json> {
 public:
  PairsReader(const std::string& name, const LineTracker& tracker)
      : name_(name), tracker_(tracker) {}

  std::vector<ContactPair> pairs;

  bool null() override { return scalar("null"); }
  bool boolean(bool) override { return scalar("a boolean"); }
  bool number_integer(number_integer_t v) override { return value(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return value(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return value(v); }
  bool string(string_t&) override { return scalar("a string"); }
  bool binary(binary_t&) override { return scalar("binary data"); }
  bool key(string_t& k) override {
    key_ = k;
    return true;
  }

  bool start_object(std::size_t) override {
    if (skip_ > 0 || skipping()) return enterSkip();
    switch (context()) {
      case Context::kRoot:
        stack_.push_back(Context::kRootObject);
        return true;
      case Context::kPairs:
        stack_.push_back(Context::kPair);
        pairs.push_back({});
        pairs.back().line = static_cast<int>(line());
        seen_p_ = seen_q_ = false;
        return true;
      default:
        return wrong("an object");
    }
  }
  bool end_object() override {
    if (skip_ > 0) return leaveSkip();
    if (stack_.back() == Context::kPair) {
      if (!seen_p_ || !seen_q_)
        fail(name_, pairs.back().line, pairLabel() + " needs \"p\" and \"q\"");
    } else if (!seen_pairs_) {
      fail(name_, line(), "no \"pairs\" array");
    }
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    if (skip_ > 0 || skipping()) return enterSkip();
    switch (context()) {
      case Context::kRoot:        // the bare array of pairs
      case Context::kRootObject:  // {"pairs": [...]}
        seen_pairs_ = true;
        stack_.push_back(Context::kPairs);
        return true;
      case Context::kPair:
        stack_.push_back(Context::kPoint);
        point_ = {};
        point_size_ = 0;
        return true;
      default:
        return wrong("an array");
    }
  }
  bool end_array() override {
    if (skip_ > 0) return leaveSkip();
    if (stack_.back() == Context::kPoint) {
      if (point_size_ != 3) fail(name_, line(), pairLabel() + ": \"" + key_ + "\" needs 3 numbers");
      ContactPair& pair = pairs.back();
      (key_ == "p" ? pair.p : pair.q) = Eigen::Vector3d(point_[0], point_[1], point_[2]);
      (key_ == "p" ? seen_p_ : seen_q_) = true;
    }
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string& last_token,
                   const nlohmann::json::exception&) override {
    fail(name_, line(), "not valid JSON (at '" + last_token.substr(0, 40) + "')");
  }

 private:
  enum class Context { kRoot, kRootObject, kPairs, kPair, kPoint };

  size_t line() const { return tracker_.token_line; }
  Context context() const { return stack_.empty() ? Context::kRoot : stack_.back(); }
  std::string pairLabel() const { return "pair " + std::to_string(pairs.size()); }

  // A value under a key the format does not know is skipped, whatever it holds.
  bool skipping() const {
    return (context() == Context::kRootObject && key_ != "pairs") ||
           (context() == Context::kPair && key_ != "p" && key_ != "q");
  }
  bool enterSkip() {
    ++skip_;
    return true;
  }
  bool leaveSkip() {
    --skip_;
    return true;
  }

  bool value(double v) {
    if (skip_ > 0 || skipping()) return true;
    if (context() != Context::kPoint) return wrong("a number");
    if (!std::isfinite(v)) fail(name_, line(), pairLabel() + ": a coordinate is not finite");
    if (point_size_ < 3) point_[point_size_] = v;
    ++point_size_;
    return true;
  }
  bool scalar(const char* what) {
    if (skip_ > 0 || skipping()) return true;
    return wrong(what);
  }
  [[noreturn]] bool wrong(const char* what) {
    switch (context()) {
      case Context::kRoot:
        fail(name_, line(),
             std::string("expected {\"pairs\": [...]} or an array of pairs, got ") + what);
      case Context::kRootObject:
        fail(name_, line(), "\"pairs\" must be an array");
      case Context::kPairs:
        fail(name_, line(),
             "pair " + std::to_string(pairs.size() + 1) +
                 " must be an object {\"p\": [x, y, z], \"q\": [x, y, z]}");
      default:
        fail(name_, line(), pairLabel() + ": \"" + key_ + "\" must be [x, y, z], got " + what);
    }
  }

  const std::string& name_;
  const LineTracker& tracker_;
  std::vector<Context> stack_;
  std::string key_;
  int skip_ = 0;
  bool seen_pairs_ = false, seen_p_ = false, seen_q_ = false;
  std::array<double, 3> point_{};
  int point_size_ = 0;
};

std::vector<ContactPair> parseJson(const std::string& text, const std::string& name) {
  LineTracker tracker;
  PairsReader reader(name, tracker);
  nlohmann::json::sax_parse(LineCountingIterator(text.data(), &tracker),
                            LineCountingIterator(text.data() + text.size(), &tracker), &reader);
  return std::move(reader.pairs);
}

bool looksLikeJson(const std::string& text, const std::string& name) {
  std::string extension = std::filesystem::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".json") return true;
  const size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && (text[first] == '{' || text[first] == '[');
}

}  // namespace

std::vector<ContactPair> parseContactPairs(const std::string& text, const std::string& name) {
  return looksLikeJson(text, name) ? parseJson(text, name) : parseCsv(text, name);
}

std::vector<ContactPair> readContactPairs(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(path, "is a directory, not a pairs file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the pairs file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "cannot read the pairs file");
  return parseContactPairs(text, path);
}

}  // namespace dk
