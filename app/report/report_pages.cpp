#include "app/report/report_pages.h"

#include <cstdio>
#include <system_error>

#include "app/files/output_files.h"
#include "app/report/page_escape.h"
#include "core/util/number_text.h"

namespace dk {

namespace fs = std::filesystem;

namespace {

// Shared by the index and the object pages; no external resource of any kind.
constexpr const char* kStyle = R"(
body { font: 14px/1.4 "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.5em; margin: 0 0 .3em; }
h2 { font-size: 1.15em; margin: 1.4em 0 .4em; }
table { border-collapse: collapse; }
th, td { border-bottom: 1px solid #ddd; padding: .35em .6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; font-weight: 600; }
td.number { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.failed td { background: #fff3f0; }
.ok { color: #1a7f37; font-weight: 600; }
.failed .result, .error { color: #b42318; }
td.result { max-width: 32em; overflow-wrap: anywhere; }
td.warnings { max-width: 28em; overflow-wrap: anywhere; }
.muted { color: #777; font-size: .9em; }
ul.warnings { margin: 0; padding-left: 1.1em; color: #8a5a00; }
img.thumb { width: 160px; height: auto; display: block; background: #fafafa; }
img.wide { max-width: 100%; height: auto; }
.grid { display: flex; flex-wrap: wrap; gap: 12px; }
.grid figure { margin: 0; width: 320px; }
.grid img { width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: .85em; color: #555; }
video, img.anim { max-width: 480px; width: 100%; height: auto; border: 1px solid #ddd; }
)";

std::string head(const std::string& title) {
  // rel=icon data: keeps the browser from asking for /favicon.ico.
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<link rel=\"icon\" href=\"data:,\">\n<title>" +
         htmlEscape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
}

std::string meshFileName(const ObjectSummary& o) {
  const std::string file = fs::path(o.status.mesh).filename().string();
  return file.empty() ? o.name : file;
}

// The folder's name where it says more than the file's name (a collision, odd characters).
std::string folderNote(const ObjectSummary& o) {
  return fs::path(meshFileName(o)).stem().string() == o.name ? std::string() : o.name;
}

std::string resultText(const ObjectSummary& o) {
  return o.status.ok ? "ok" : "failed: " + (o.status.error.empty() ? "unknown" : o.status.error);
}

std::string bestText(const ObjectSummary& o) {
  return o.best_quality ? fixedDigits(*o.best_quality, 3) : "\u2013";
}

std::string fitText(const ObjectSummary& o) {
  return o.analysed ? significantDigits(o.fit_node_max, 2) + " / " +
                          significantDigits(o.fit_coverage_max, 2)
                    : "\u2013";
}

std::string count(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

std::string totals(const std::vector<ObjectSummary>& objects) {
  size_t failed = 0;
  for (const ObjectSummary& o : objects) failed += o.status.ok ? 0 : 1;
  return count(objects.size(), "object") + ": " + std::to_string(objects.size() - failed) +
         " ok, " + std::to_string(failed) + " failed";
}

// FOLDER relative to PAGE_DIR, resolving symbolic links where the folders exist.
fs::path relativeFolder(const fs::path& folder, const fs::path& page_dir) {
  std::error_code error;
  fs::path from = fs::weakly_canonical(page_dir, error);
  if (error) from = fs::absolute(page_dir).lexically_normal();
  fs::path to = fs::weakly_canonical(folder, error);
  if (error) to = fs::absolute(folder).lexically_normal();
  const fs::path relative = to.lexically_relative(from);
  return relative.empty() ? to : relative;
}

// The links of one object: label and file, those present.
struct Link {
  std::string label;
  std::string file;
};

std::vector<Link> objectLinks(const ObjectSummary& o) {
  std::vector<Link> links;
  if (o.has("overview.png")) links.push_back({"overview", "overview.png"});
  if (o.has("sheet.png")) links.push_back({"sheet", "sheet.png"});
  if (o.has("index.html") && !o.panels.empty()) links.push_back({"panels", "index.html#panels"});
  if (o.has("turntable.mp4")) links.push_back({"video", "turntable.mp4"});
  if (o.has("turntable.webp")) links.push_back({"animation", "turntable.webp"});
  if (o.has("analysis.json")) links.push_back({"analysis.json", "analysis.json"});
  if (o.has("index.html")) links.push_back({"page", "index.html"});
  return links;
}

// A link target: the folder's URL, then `file` (which may carry a #fragment, left as is).
std::string url(const fs::path& folder, const std::string& file) {
  const size_t hash = file.find('#');
  const std::string path = urlPath(folder / file.substr(0, hash));
  return hash == std::string::npos ? path : path + file.substr(hash);
}

std::string htmlRow(const ObjectSummary& o, const fs::path& page_dir) {
  const fs::path folder = relativeFolder(o.folder, page_dir);
  std::string row = std::string("<tr class=\"") + (o.status.ok ? "ok-row" : "failed") +
                    "\" id=\"object-" + htmlEscape(o.name) + "\">\n<td>";
  if (o.has("thumb.png")) {
    const std::string target = o.has("index.html") ? "index.html" : "thumb.png";
    row += "<a href=\"" + htmlEscape(url(folder, target)) + "\"><img class=\"thumb\" src=\"" +
           htmlEscape(url(folder, "thumb.png")) + "\" alt=\"" + htmlEscape(o.name) + "\"></a>";
  }
  row += "</td>\n<td><span title=\"" + htmlEscape(o.status.mesh) + "\">" +
         htmlEscape(meshFileName(o)) + "</span>";
  if (!folderNote(o).empty())
    row += "<br><span class=\"muted\">" + htmlEscape(folderNote(o)) + "/</span>";
  row += "</td>\n";
  row += "<td class=\"result\">" +
         (o.status.ok ? std::string("<span class=\"ok\">ok</span>") : htmlEscape(resultText(o))) +
         "</td>\n";
  row += "<td class=\"number\">" + (o.analysed ? std::to_string(o.kernels) : "\u2013") +
         "</td>\n<td class=\"number\">" + bestText(o) + "</td>\n<td class=\"number\">" +
         fitText(o) + "</td>\n<td class=\"warnings\">";
  if (!o.warnings.empty()) {
    row += "<ul class=\"warnings\">";
    for (const std::string& w : o.warnings) row += "<li>" + htmlEscape(w) + "</li>";
    row += "</ul>";
  }
  row += "</td>\n<td>";
  bool first = true;
  for (const Link& link : objectLinks(o)) {
    row += (first ? "" : " \u00b7 ") + std::string("<a href=\"") +
           htmlEscape(url(folder, link.file)) + "\">" + htmlEscape(link.label) + "</a>";
    first = false;
  }
  return row + "</td>\n</tr>\n";
}

std::string markdownRow(const ObjectSummary& o, const fs::path& page_dir) {
  const fs::path folder = relativeFolder(o.folder, page_dir);
  std::string row = "| ";
  if (o.has("thumb.png"))
    row += "[![" + markdownEscape(o.name) + "](" + url(folder, "thumb.png") + ")](" +
           url(folder, o.has("index.html") ? "index.html" : "thumb.png") + ")";
  row += " | " + markdownEscape(meshFileName(o)) +
         (folderNote(o).empty() ? "" : " (" + markdownEscape(folderNote(o)) + "/)") + " | " +
         (o.status.ok ? "ok" : "**" + markdownEscape(resultText(o)) + "**") + " | " +
         (o.analysed ? std::to_string(o.kernels) : "\u2013") + " | " + bestText(o) + " | " +
         fitText(o) + " | ";
  for (size_t i = 0; i < o.warnings.size(); ++i)
    row += (i ? "; " : "") + markdownEscape(o.warnings[i]);
  row += " | ";
  bool first = true;
  for (const Link& link : objectLinks(o)) {
    row += (first ? "" : " \u00b7 ") + std::string("[") + markdownEscape(link.label) + "](" +
           url(folder, link.file) + ")";
    first = false;
  }
  return row + " |\n";
}

std::string figure(const std::string& file, const std::string& caption) {
  const std::string href = htmlEscape(urlPath(file));
  return "<figure><a href=\"" + href + "\"><img src=\"" + href + "\" alt=\"" + htmlEscape(caption) +
         "\"></a><figcaption>" + htmlEscape(caption) + "</figcaption></figure>\n";
}

}  // namespace

std::string reportIndexHtml(const std::vector<ObjectSummary>& objects, const fs::path& page_dir) {
  std::string page = head("dkgrasp report");
  page += "<h1>dkgrasp report</h1>\n<p class=\"muted\">" + htmlEscape(totals(objects)) +
          ". Fit error, unit frame (farthest vertex at 1): the farthest node from the surface "
          "(nodes bridging a hole or a concavity) / the farthest point of the surface from the "
          "model (parts it truncates). Click a picture for the object's page.</p>\n";
  page +=
      "<table>\n<thead><tr><th></th><th>object</th><th>result</th><th>kernels</th>"
      "<th>best F</th><th>fit error<br><span class=\"muted\">node / surface</span></th>"
      "<th>warnings</th><th>files</th></tr></thead>\n<tbody>\n";
  for (const ObjectSummary& o : objects) page += htmlRow(o, page_dir);
  page +=
      "</tbody>\n</table>\n<p class=\"muted\">dkgrasp " DKGRASP_VERSION "</p>\n</body>\n</html>\n";
  return page;
}

std::string reportMarkdown(const std::vector<ObjectSummary>& objects, const fs::path& page_dir) {
  std::string page = "# dkgrasp report\n\n" + totals(objects) +
                     ". Fit error, unit frame: the farthest node from the surface / the "
                     "farthest point of the surface from the model.\n\n"
                     "| | object | result | kernels | best F | fit error | warnings | files |\n"
                     "|---|---|---|---:|---:|---:|---|---|\n";
  for (const ObjectSummary& o : objects) page += markdownRow(o, page_dir);
  return page;
}

std::string objectPageHtml(const ObjectSummary& o) {
  std::string page = head(meshFileName(o) + " \u00b7 dkgrasp");
  page += "<h1>" + htmlEscape(meshFileName(o)) + "</h1>\n<p class=\"muted\">" +
          htmlEscape(o.status.mesh) + "</p>\n<p>" +
          (o.status.ok ? std::string("<span class=\"ok\">ok</span>")
                       : "<span class=\"error\">" + htmlEscape(resultText(o)) + "</span>");
  if (o.analysed)
    page += " \u00b7 " + count(static_cast<size_t>(o.kernels), "kernel") + " \u00b7 best F " +
            bestText(o) + " \u00b7 fit error " + fitText(o) +
            " (farthest node from the surface / surface from the model, unit frame)";
  page += "</p>\n";
  if (!o.warnings.empty()) {
    page += "<ul class=\"warnings\">";
    for (const std::string& w : o.warnings) page += "<li>" + htmlEscape(w) + "</li>";
    page += "</ul>\n";
  }
  // The overview first: it reads at screen size; the sheet has every panel.
  if (o.has("overview.png"))
    page +=
        "<h2 id=\"overview\">Overview</h2>\n<a href=\"overview.png\"><img class=\"wide\" "
        "src=\"overview.png\" alt=\"overview\"></a>\n";
  if (o.has("sheet.png"))
    page +=
        "<h2 id=\"sheet\">Sheet</h2>\n<a href=\"sheet.png\"><img class=\"wide\" "
        "src=\"sheet.png\" alt=\"sheet\"></a>\n";
  if (o.has("turntable.mp4") || o.has("turntable.webp")) {
    page += "<h2 id=\"turntable\">Turntable</h2>\n<div class=\"grid\">";
    if (o.has("turntable.mp4"))
      page += "<video src=\"turntable.mp4\" controls loop muted preload=\"metadata\"></video>";
    if (o.has("turntable.webp"))
      page += "<img class=\"anim\" src=\"turntable.webp\" alt=\"turntable\">";
    page += "</div>\n";
  }
  if (!o.panels.empty()) {
    page += "<h2 id=\"panels\">Panels</h2>\n<div class=\"grid\">\n";
    for (const std::string& p : o.panels) page += figure(p, fs::path(p).stem().string());
    page += "</div>\n";
  }
  if (!o.candidates.empty()) {
    page += "<h2 id=\"candidates\">Grasp candidates</h2>\n<div class=\"grid\">\n";
    for (const std::string& c : o.candidates) page += figure(c, fs::path(c).stem().string());
    page += "</div>\n";
  }
  std::string data;
  for (const char* file : {"analysis.json", "model.ply"})
    if (o.has(file))
      data +=
          std::string(data.empty() ? "" : " \u00b7 ") + "<a href=\"" + file + "\">" + file + "</a>";
  if (!data.empty()) page += "<h2 id=\"data\">Data</h2>\n<p>" + data + "</p>\n";
  return page + "</body>\n</html>\n";
}

void writeReportPages(const std::vector<ObjectSummary>& objects, const fs::path& page_dir,
                      const std::string& html_name, const std::string& markdown_name) {
  ensureDirectory(page_dir);
  writeFileAtomically(page_dir / html_name, reportIndexHtml(objects, page_dir));
  writeFileAtomically(page_dir / markdown_name, reportMarkdown(objects, page_dir));
}

}  // namespace dk
