// The pieces of the report that need no binary: escaping for pages, folder names, shards.
#include "app/report/report_pages.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "app/report/manifest.h"
#include "app/report/object_names.h"
#include "app/report/object_summary.h"
#include "app/report/page_escape.h"
#include "core/util/errors.h"

namespace dk {
namespace {

TEST(PageEscape, HtmlEscapesMarkupQuotesAndControlCharacters) {
  EXPECT_EQ(htmlEscape("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(htmlEscape("line\nbreak\x1b[31m"), "line break [31m");
  EXPECT_EQ(htmlEscape("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 passes
}

TEST(PageEscape, MarkdownKeepsACellOneCellAndInert) {
  EXPECT_EQ(markdownEscape("a|b"), "a\\|b");
  EXPECT_EQ(markdownEscape("*x* _y_ `z` [l](u) ~s~ \\"),
            "\\*x\\* \\_y\\_ \\`z\\` \\[l\\](u) \\~s\\~ \\\\");
  EXPECT_EQ(markdownEscape("<img src=x onerror=alert(1)>"), "&lt;img src=x onerror=alert(1)&gt;");
  EXPECT_EQ(markdownEscape("&#39;"), "&amp;#39;");  // an entity in a name stays text
  EXPECT_EQ(markdownEscape("two\nlines"), "two lines");
}

TEST(PageEscape, UrlPathEncodesEverySegmentButKeepsSlashes) {
  EXPECT_EQ(urlPath("duck/sheet.png"), "duck/sheet.png");
  EXPECT_EQ(urlPath("../shard 1/a#b/x?.png"), "../shard%201/a%23b/x%3F.png");
  EXPECT_EQ(urlPath("caf\xc3\xa9/(1)"), "caf%C3%A9/%281%29");
}

TEST(ObjectNames, CollisionsGetNumberedInListOrderIgnoringCase) {
  const std::vector<std::string> names =
      objectFolderNames({"a/duck.obj", "b/duck.stl", "c/Duck.obj", "duck-2.obj", "d/duck.obj"});
  EXPECT_EQ(names, (std::vector<std::string>{"duck", "duck-2", "Duck-3", "duck-2-2", "duck-4"}));
  EXPECT_EQ(
      objectFolderNames({"a/duck.obj", "b/duck.stl", "c/Duck.obj", "duck-2.obj", "d/duck.obj"}),
      names);  // deterministic
}

TEST(ObjectNames, UnsafeCharactersBecomeUnderscoresAndNothingIsEmpty) {
  const std::vector<std::string> names =
      objectFolderNames({"x/a b<c>.obj", "x/.obj", "x/\xc3\xa9t\xc3\xa9.obj", "x/index.html.obj",
                         "x/" + std::string(200, 'z') + ".obj"});
  EXPECT_EQ(names[0], "a_b_c_");
  EXPECT_EQ(names[1], "_obj");  // a dot file: its stem is the whole name
  EXPECT_EQ(names[2], "__t__");
  EXPECT_EQ(names[3], "index_html");  // never a page's name
  EXPECT_EQ(names[4], std::string(80, 'z'));
  EXPECT_EQ(objectFolderNames({"/"}).front(), "mesh");
}

TEST(Shards, ParseAndPartition) {
  EXPECT_EQ(parseShard("0/1").count, 1);
  EXPECT_EQ(parseShard("3/4").index, 3);
  for (const char* bad : {"4/4", "", "/", "1", "a/b", "-1/2", "1/-2", "1/0", " 1/2", "1/2/3",
                          "9999999999/99999999999"})
    EXPECT_THROW(parseShard(bad), OptionError) << bad;
  std::multiset<size_t> seen;
  for (int i = 0; i < 4; ++i)
    for (const size_t p : shardPositions(10, Shard{i, 4})) seen.insert(p);
  EXPECT_EQ(seen, (std::multiset<size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(shardPositions(10, Shard{1, 4}), (std::vector<size_t>{1, 5, 9}));
  EXPECT_TRUE(shardPositions(2, Shard{3, 4}).empty());
}

TEST(Manifest, MeshFileNames) {
  for (const char* yes :
       {"a.obj", "A.STL", "b.ply", "c.Off", "d.glb", "e.gltf", "f.3ds", "g.dae", "h.fbx"})
    EXPECT_TRUE(isMeshFileName(yes)) << yes;
  for (const char* no : {"a.txt", "obj", ".obj", "a.obj.bak", "a.", "README"})
    EXPECT_FALSE(isMeshFileName(no)) << no;
}

TEST(ReportPages, FitErrorIsTheFarthestNodeAndTheFarthestSurfacePoint) {
  // The mean node distance is about 1e-17 once nodes are projected onto S; the page shows the
  // two distances that can be large: nodes off S (bridges) and S off the model (truncation).
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("dkgrasp_report_pages_" + std::to_string(getpid())) /
                                       "dino";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "analysis.json")
      << R"({"direction_kernels": [], "grasps": [], "input": {"warnings": []},
            "model": {"fit": {"mean_distance": 1e-17, "max_distance": 0.0707,
                              "coverage_max_distance": 0.363}}})";
  ObjectStatus status;
  status.mesh = "dino.off";
  status.ok = true;
  const ObjectSummary o = summarizeObjectFolder(folder, status);
  ASSERT_TRUE(o.analysed);
  const std::string html = reportIndexHtml({o}, folder.parent_path());
  EXPECT_NE(html.find("0.071 / 0.36"), std::string::npos) << html;
  EXPECT_NE(reportMarkdown({o}, folder.parent_path()).find("0.071 / 0.36"), std::string::npos);
  EXPECT_NE(objectPageHtml(o).find("0.071 / 0.36"), std::string::npos);
  EXPECT_EQ(html.find("1e-17"), std::string::npos);
  std::filesystem::remove_all(folder.parent_path());
}

}  // namespace
}  // namespace dk
