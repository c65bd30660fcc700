#include "app/report/page_escape.h"

#include <cstdio>

namespace dk {

namespace {

// Appends `c` HTML-escaped; returns false when `c` needs no escaping.
bool appendHtmlEntity(std::string& out, unsigned char c) {
  switch (c) {
    case '&':
      out += "&amp;";
      return true;
    case '<':
      out += "&lt;";
      return true;
    case '>':
      out += "&gt;";
      return true;
    case '"':
      out += "&quot;";
      return true;
    case '\'':
      out += "&#39;";
      return true;
    default:
      // A control character would break a Markdown row, and means nothing on a page.
      if (c < 0x20 || c == 0x7f) {
        out += ' ';
        return true;
      }
      return false;
  }
}

}  // namespace

std::string htmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const unsigned char c : text)
    if (!appendHtmlEntity(out, c)) out += static_cast<char>(c);
  return out;
}

std::string markdownEscape(std::string_view text) {
  // Inside a table cell nothing starts a line, so block syntax (# + - . at a line start) is
  // harmless; what is left: escapes, code, emphasis, links, cell separators, strikethrough.
  constexpr std::string_view kMarkdown = "\\`*_[]|~";
  std::string out;
  out.reserve(text.size());
  for (const unsigned char c : text) {
    if (appendHtmlEntity(out, c)) continue;
    if (kMarkdown.find(static_cast<char>(c)) != std::string_view::npos) out += '\\';
    out += static_cast<char>(c);
  }
  return out;
}

std::string urlPath(const std::filesystem::path& relative) {
  std::string out;
  for (const std::filesystem::path& segment : relative) {
    if (!out.empty()) out += '/';
    for (const unsigned char c : segment.string()) {
      const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                              (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_' ||
                              c == '~';
      if (unreserved) {
        out += static_cast<char>(c);
      } else {
        char encoded[4];
        std::snprintf(encoded, sizeof encoded, "%%%02X", c);
        out += encoded;
      }
    }
  }
  return out;
}

}  // namespace dk
