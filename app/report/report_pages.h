// The report's pages: DIR/index.html (self-contained: inline CSS, relative links, no script,
// nothing from the network), DIR/report.md (the same table for CI systems that render
// Markdown) and each object's own page, DIR/<name>/index.html. Everything that comes from a
// file name or a message is escaped; links are percent-encoded relative paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/report/object_summary.h"

namespace dk {

/// The index page for `objects` (in the given order), its links relative to `page_dir`.
std::string reportIndexHtml(const std::vector<ObjectSummary>& objects,
                            const std::filesystem::path& page_dir);

/// The same table in Markdown, links relative to `page_dir`.
std::string reportMarkdown(const std::vector<ObjectSummary>& objects,
                           const std::filesystem::path& page_dir);

/// The object's own page (its folder's index.html): summary, sheet, turntable, panels,
/// candidates and data files, linked relative to the folder.
std::string objectPageHtml(const ObjectSummary& object);

/// Writes PAGE_DIR/<html_name> and PAGE_DIR/<markdown_name> (atomically). Throws OutputError.
void writeReportPages(const std::vector<ObjectSummary>& objects,
                      const std::filesystem::path& page_dir, const std::string& html_name,
                      const std::string& markdown_name);

}  // namespace dk
