// Runs the objects of a report or batch in worker processes, then writes the pages.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/report/report_object.h"

namespace dk {

/// How a report or batch runs.
struct ReportRunOptions {
  ObjectOptions object;                     ///< what every object gets
  std::filesystem::path out_dir;            ///< DIR: objects in DIR/<name>/, pages in DIR/
  int jobs = 1;                             ///< worker processes, each with its own renderer
  bool skip_complete = false;               ///< batch: skip objects whose outputs are complete
  bool verbose = false;                     ///< one line per object: time and memory
  std::string html_name = "index.html";     ///< the index page's file name in DIR
  std::string markdown_name = "report.md";  ///< the Markdown page's file name in DIR
};

/// Runs the objects at `positions` of `mesh_paths` (folder names are given over the whole
/// list, so that every shard names an object alike), writes DIR/<html_name> and
/// DIR/<markdown_name> for those objects, prints the index page's path on stdout, one line per
/// failed object and a summary on stderr. Returns false when an object failed.
/// Throws OutputError when DIR or a page cannot be written.
bool runReport(const std::vector<std::string>& mesh_paths, const std::vector<size_t>& positions,
               const ReportRunOptions& options);

/// Writes the pages of every object folder found in `dirs` into OUT (links relative to OUT),
/// objects in byte order of folder names (then in the order of `dirs`). Prints the index
/// page's path. Returns false when a listed object failed. Throws InputError for
/// a DIR that is not a folder, OutputError when OUT cannot be written.
bool mergeReports(const std::vector<std::filesystem::path>& dirs,
                  const std::filesystem::path& out_dir);

}  // namespace dk
