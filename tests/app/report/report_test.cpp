// `dkgrasp report` through the real binary: two good meshes and a bad file (exit code, both
// pages list all three with the error, every link resolves), the same outputs with one or two
// jobs, names that collide, escaping of file names, and usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "core/util/errors.h"
#include "tests/app/support/report_test_support.h"

namespace dk {
namespace {

namespace fs = std::filesystem;
using test::pageLinks;
using test::readFile;
using test::runDkgrasp;
using test::RunResult;

const std::string kBox = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";
const std::string kPyramid = std::string(DKGRASP_TEST_DATA) + "/pyramid_25mm.stl";
const std::string kGarbage = std::string(DKGRASP_TEST_DATA) + "/bad/garbage.obj";

// Small and quick: the smallest panels, level 2, two candidates, a short small turntable.
const std::vector<std::string> kSmall = {"--size",           "128", "--candidates",       "2",
                                         "--level",          "2",   "--turntable-frames", "8",
                                         "--turntable-size", "128", "--no-timings"};

std::vector<std::string> reportArgs(const std::vector<std::string>& meshes, const fs::path& out,
                                    int jobs) {
  std::vector<std::string> args = {"report"};
  args.insert(args.end(), meshes.begin(), meshes.end());
  args.insert(args.end(), {"-o", out.string(), "--jobs", std::to_string(jobs)});
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  return args;
}

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(readFile(path)); }

// Every relative link of `page` names a file that exists; none leaves for the network.
void expectLinksResolve(const fs::path& page) {
  const std::vector<std::string> links = pageLinks(page);
  EXPECT_FALSE(links.empty()) << page;
  for (const std::string& link : links) {
    if (link.empty()) continue;  // a #fragment on the page itself
    EXPECT_EQ(link.find("://"), std::string::npos) << page << ": " << link;
    EXPECT_NE(link.front(), '/') << page << ": absolute link " << link;
    EXPECT_TRUE(fs::is_regular_file(page.parent_path() / link)) << page << ": " << link;
  }
}

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The pages' rows: <tr class=...> in index.html, table rows after the header in report.md.
size_t htmlRows(const std::string& html) { return countOf(html, "<tr class="); }
size_t markdownRows(const std::string& md) { return countOf(md, "\n| ") - 1; }

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::freshTestDir("report");
    scratch_ = root_ / "scratch";
    fs::create_directories(scratch_);
  }
  void TearDown() override {
    std::error_code ignored;
    if (!HasFailure()) fs::remove_all(root_, ignored);
  }
  fs::path root_, scratch_;
};

TEST_F(ReportTest, TwoGoodMeshesAndABadFile) {
  const fs::path out = root_ / "out";
  const RunResult r = runDkgrasp(reportArgs({kBox, kPyramid, kGarbage}, out, 2), scratch_);
  ASSERT_EQ(r.code(), kExitPartial) << "status " << r.status << "\n" << r.err;
  EXPECT_EQ(r.out, (out / "index.html").string() + "\n");

  // The failure: one line on stderr naming the file, and the same message in both pages.
  const std::string prefix = "dkgrasp: " + kGarbage + ": ";
  const size_t line = r.err.find(prefix);
  ASSERT_NE(line, std::string::npos) << r.err;
  const size_t start = line + prefix.size();
  const std::string problem = r.err.substr(start, r.err.find('\n', start) - start);
  ASSERT_FALSE(problem.empty());
  EXPECT_EQ(countOf(r.err, "garbage.obj"), 1u) << r.err;

  const std::string html = readFile(out / "index.html");
  const std::string md = readFile(out / "report.md");
  EXPECT_EQ(htmlRows(html), 3u) << html;
  EXPECT_EQ(markdownRows(md), 3u) << md;
  for (const char* name : {"box_25mm.stl", "pyramid_25mm.stl", "garbage.obj"}) {
    EXPECT_NE(html.find(name), std::string::npos) << name;
    EXPECT_NE(md.find(std::regex_replace(name, std::regex("_"), "\\_")), std::string::npos)
        << name << "\n"
        << md;
  }
  EXPECT_NE(html.find(problem), std::string::npos) << problem;
  EXPECT_NE(md.find(problem), std::string::npos) << problem;

  // The good objects have everything; the bad one its status and page.
  for (const char* name : {"box_25mm", "pyramid_25mm"}) {
    const fs::path folder = out / name;
    const nlohmann::json status = readJson(folder / "status.json");
    EXPECT_TRUE(status.at("ok").get<bool>()) << status.dump();
    for (const char* file :
         {"overview.png", "sheet.png", "thumb.png", "index.html", "analysis.json", "model.ply"})
      EXPECT_TRUE(fs::is_regular_file(folder / file)) << folder / file;
    size_t panels = 0;
    for (const auto& entry : fs::directory_iterator(folder / "panels"))
      panels += entry.is_regular_file();
    EXPECT_EQ(panels, 12u);
    EXPECT_FALSE(readJson(folder / "analysis.json").at("grasps").empty());
    const std::string object_page = readFile(folder / "index.html");
    EXPECT_NE(object_page.find("panels/01-input.png"), std::string::npos);
    EXPECT_NE(object_page.find("src=\"overview.png\""), std::string::npos);
    EXPECT_NE(object_page.find("src=\"sheet.png\""), std::string::npos);
    EXPECT_TRUE(fs::is_regular_file(folder / "turntable.mp4"));
    EXPECT_TRUE(fs::is_regular_file(folder / "turntable.webp"));
    EXPECT_NE(html.find(std::string(name) + "/turntable.mp4"), std::string::npos);
    EXPECT_NE(object_page.find("<video src=\"turntable.mp4\""), std::string::npos);
    expectLinksResolve(folder / "index.html");
  }
  const nlohmann::json bad = readJson(out / "garbage" / "status.json");
  EXPECT_FALSE(bad.at("ok").get<bool>());
  EXPECT_NE(bad.at("error").get<std::string>().find(problem), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "garbage" / "sheet.png"));
  expectLinksResolve(out / "index.html");
  expectLinksResolve(out / "report.md");
  // Each good row links the object's overview, sheet and panels (and its video when built).
  for (const char* name : {"box_25mm", "pyramid_25mm"}) {
    const std::vector<std::string> links = pageLinks(out / "index.html");
    for (const std::string target : {"/overview.png", "/sheet.png", "/index.html", "/thumb.png"})
      EXPECT_NE(std::find(links.begin(), links.end(), name + target), links.end())
          << name << target;
  }
}

TEST_F(ReportTest, SameOutputsWithOneOrTwoJobs) {
  const fs::path one = root_ / "one", two = root_ / "two";
  const RunResult r1 = runDkgrasp(reportArgs({kBox, kPyramid}, one, 1), scratch_);
  ASSERT_EQ(r1.code(), kExitOk) << r1.err;
  const RunResult r2 = runDkgrasp(reportArgs({kBox, kPyramid}, two, 2), scratch_);
  ASSERT_EQ(r2.code(), kExitOk) << r2.err;
  std::set<fs::path> files_one, files_two;
  for (const auto& e : fs::recursive_directory_iterator(one))
    if (e.is_regular_file()) files_one.insert(fs::relative(e.path(), one));
  for (const auto& e : fs::recursive_directory_iterator(two))
    if (e.is_regular_file()) files_two.insert(fs::relative(e.path(), two));
  EXPECT_EQ(files_one, files_two);
  EXPECT_GT(files_one.size(), 30u);
  for (const fs::path& file : files_one) {
    if (file.filename() == "analysis.json") {
      // Deterministic but for the times (docs/analysis-schema.md).
      nlohmann::json a = readJson(one / file), b = readJson(two / file);
      for (nlohmann::json* j : {&a, &b}) {
        j->erase("timings_ms");
        j->at("search").erase("ms");
      }
      EXPECT_EQ(a, b) << file;
    } else {
      EXPECT_TRUE(readFile(one / file) == readFile(two / file)) << file << " differs";
    }
  }
}

TEST_F(ReportTest, NamesThatCollideGetTheirOwnFoldersAndAreEscaped) {
  // A real box in a/, then garbage under the same stem in b/ and c/ (another case), and a
  // file name full of characters a page must escape.
  const fs::path in = root_ / "in";
  for (const char* sub : {"a", "b", "c", "d"}) fs::create_directories(in / sub);
  fs::copy_file(kBox, in / "a" / "box.stl");
  fs::copy_file(kGarbage, in / "b" / "box.stl");
  fs::copy_file(kGarbage, in / "c" / "BOX.stl");
  const std::string weird_name = "we<i>rd & \"x\" | 'y'.stl";
  fs::copy_file(kGarbage, in / "d" / weird_name);
  const std::vector<std::string> meshes = {
      (in / "a" / "box.stl").string(), (in / "b" / "box.stl").string(),
      (in / "c" / "BOX.stl").string(), (in / "d" / weird_name).string()};
  const fs::path out = root_ / "out";
  for (int run = 0; run < 2; ++run) {  // the same list gives the same folders every time
    const RunResult r = runDkgrasp(reportArgs(meshes, out, 2), scratch_);
    ASSERT_EQ(r.code(), kExitPartial) << r.err;
    const std::pair<const char*, size_t> expected[] = {
        {"box", 0}, {"box-2", 1}, {"BOX-3", 2}, {"we_i_rd____x_____y_", 3}};
    std::set<fs::path> folders;
    for (const auto& e : fs::directory_iterator(out))
      if (e.is_directory()) folders.insert(e.path().filename());
    EXPECT_EQ(folders.size(), 4u);
    for (const auto& [folder, index] : expected) {
      ASSERT_TRUE(fs::is_regular_file(out / folder / "status.json")) << folder;
      EXPECT_EQ(readJson(out / folder / "status.json").at("mesh"), meshes[index]) << folder;
    }
    EXPECT_TRUE(fs::is_regular_file(out / "box" / "sheet.png"));
    EXPECT_FALSE(fs::exists(out / "box-2" / "sheet.png"));
  }
  const std::string html = readFile(out / "index.html");
  const std::string md = readFile(out / "report.md");
  for (const std::string* page : {&html, &md}) {
    EXPECT_EQ(page->find("<i>"), std::string::npos) << *page;
    EXPECT_EQ(page->find("\"x\""), std::string::npos) << *page;
  }
  EXPECT_NE(html.find("we&lt;i&gt;rd &amp; &quot;x&quot; | &#39;y&#39;.stl"), std::string::npos)
      << html;
  EXPECT_NE(md.find("we&lt;i&gt;rd &amp; &quot;x&quot; \\| &#39;y&#39;.stl"), std::string::npos)
      << md;
  EXPECT_EQ(markdownRows(md), 4u) << md;  // the | did not split a row
  expectLinksResolve(out / "index.html");
  expectLinksResolve(out / "report.md");
}

TEST_F(ReportTest, UsageErrors) {
  const fs::path out = root_ / "out";
  // Each message names the flag the user typed (the turntable's checks name their fields, which
  // the report binds to --turntable-*).
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"report", "-o", out.string()}, "MESH"},                          // no mesh
      {{"report", kBox}, "--out"},                                       // no -o
      {{"report", kBox, "-o", out.string(), "--jobs", "0"}, "--jobs"},   // no worker
      {{"report", kBox, "-o", out.string(), "--size", "64"}, "--size"},  // panel too small
      {{"report", kBox, "-o", out.string(), "--up", "w"}, "--up"},
      {{"report", kBox, "-o", out.string(), "--turntable-frames", "-1"}, "--turntable-frames"},
      {{"report", kBox, "-o", out.string(), "--turntable-frames", "2"}, "--turntable-frames"},
      // odd: H.264 refuses
      {{"report", kBox, "-o", out.string(), "--turntable-size", "129"}, "--turntable-size"},
      {{"report", kBox, "-o", out.string(), "--turntable-layers", "kernels,nonsense"},
       "--turntable-layers: unknown layer 'nonsense'"},
      {{"report", kBox, "-o", out.string(), "--merge", root_.string()}, "not both"},
  };
  for (const auto& [args, mention] : cases) {
    const RunResult r = runDkgrasp(args, scratch_, 60);
    EXPECT_EQ(r.code(), kExitUsage) << args.back() << ": " << r.err;
    EXPECT_EQ(countOf(r.err, "\n"), 1u) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << mention << " not in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args.back();
  }
}

}  // namespace
}  // namespace dk
