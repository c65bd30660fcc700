// Escaping text from file names and messages for the report pages (HTML, Markdown, URLs).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace dk {

/// `text` safe inside HTML text and quoted attribute values: & < > " ' as entities, control
/// characters (a newline in a file name) as spaces, so that a row stays one line.
std::string htmlEscape(std::string_view text);

/// `text` safe inside a Markdown table cell: HTML-escaped (GitHub and GitLab pass raw HTML
/// through) and the characters Markdown interprets (\ ` * _ [ ] | ~) backslash-escaped.
std::string markdownEscape(std::string_view text);

/// A relative path as a URL path: '/' between segments, every byte but unreserved ones
/// (RFC 3986: A-Z a-z 0-9 - . _ ~) percent-encoded, so any folder name links correctly.
std::string urlPath(const std::filesystem::path& relative);

}  // namespace dk
