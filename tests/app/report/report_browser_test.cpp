// The report's pages in a real browser: Debian's chromium, headless. Every image of the index
// page and of the object pages loads (naturalWidth > 0), no resource fails and nothing reaches
// the console; a screenshot of the index is saved (report-browser-index.png in the working
// folder, i.e. build/tests/ under ctest) for a person to look at. Skipped, saying so, when
// chromium is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "core/util/errors.h"
#include "tests/app/support/report_test_support.h"

namespace dk {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::RunResult;

// Injected first into <head> of a copy of the page (same folder, so links resolve alike): it
// records every failed resource and script error, and after the load event (all images done)
// writes the images' state into the DOM, which --dump-dom prints.
constexpr const char* kProbe = R"(<script>
var dkErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target;
  dkErrors.push((t && (t.src || t.href)) || e.message);
}, true);
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                     .map(function (i) { return i.getAttribute('src'); });
  var out = document.createElement('pre');
  out.textContent = 'DKPROBE images=' + images.length + ' broken=' + JSON.stringify(broken) +
                    ' errors=' + JSON.stringify(dkErrors) + ' DKEND';
  document.body.appendChild(out);
});
</script>)";

struct PageCheck {
  int images = -1;
  std::string broken, errors, console;
};

class ReportBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = test::findOnPath("chromium");
    if (chromium_.empty())
      GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it): the report "
                      "pages are not tested in a browser";
    root_ = test::freshTestDir("report_browser");
    scratch_ = root_ / "scratch";
    fs::create_directories(scratch_);
  }
  void TearDown() override {
    std::error_code ignored;
    if (!HasFailure() && !root_.empty()) fs::remove_all(root_, ignored);
  }

  // Headless chromium with a fresh profile, no GPU and nothing from the network.
  RunResult chromium(const std::vector<std::string>& args) {
    std::vector<std::string> all = {
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--user-data-dir=" + (root_ / ("profile-" + std::to_string(runs_++))).string(),
        "--enable-logging=stderr",
        "--v=0"};
    all.insert(all.end(), args.begin(), args.end());
    return test::runProgram(chromium_, all, scratch_, 120);
  }

  PageCheck check(const fs::path& page) {
    std::string html = readFile(page);
    const size_t head = html.find("<head>");
    EXPECT_NE(head, std::string::npos) << page;
    html.insert(head + 6, kProbe);
    const fs::path probe = page.parent_path() / ("probe-" + page.filename().string());
    std::ofstream(probe, std::ios::binary) << html;
    const RunResult r =
        chromium({"--virtual-time-budget=10000", "--dump-dom", "file://" + probe.string()});
    fs::remove(probe);
    EXPECT_EQ(r.code(), 0) << page << "\n" << r.err;
    PageCheck c;
    std::smatch m;
    const std::regex result(R"(DKPROBE images=(\d+) broken=(\S*) errors=(.*?) DKEND)");
    if (std::regex_search(r.out, m, result)) {
      c.images = std::stoi(m[1].str());
      c.broken = m[2].str();
      c.errors = m[3].str();
    }
    // Console messages (script errors, console.error, ...) are logged as ":CONSOLE".
    const std::regex console(R"([^\n]*:CONSOLE[^\n]*)");
    for (std::sregex_iterator it(r.err.begin(), r.err.end(), console), end; it != end; ++it)
      c.console += it->str() + "\n";
    return c;
  }

  std::string chromium_;
  fs::path root_, scratch_;
  int runs_ = 0;
};

size_t imgTags(const fs::path& page) {
  const std::string html = readFile(page);
  size_t n = 0;
  for (size_t at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1))
    ++n;
  return n;
}

TEST_F(ReportBrowserTest, EveryImageLoadsAndTheConsoleStaysQuiet) {
  // A good mesh, a bad file, and a bad file whose name the pages must escape.
  const fs::path in = root_ / "in";
  fs::create_directories(in);
  fs::copy_file(std::string(DKGRASP_TEST_DATA) + "/bad/garbage.obj", in / "a <b> & \"c\".obj");
  const fs::path out = root_ / "out";
  const RunResult r = test::runDkgrasp(
      {"report", std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl",
       std::string(DKGRASP_TEST_DATA) + "/bad/garbage.obj", (in / "a <b> & \"c\".obj").string(),
       "-o", out.string(), "--size", "128", "--candidates", "2", "--level", "2",
       "--turntable-frames", "8", "--turntable-size", "128", "--jobs", "2"},
      scratch_);
  ASSERT_EQ(r.code(), kExitPartial) << r.err;

  for (const fs::path& page :
       {out / "index.html", out / "box_25mm" / "index.html", out / "garbage" / "index.html"}) {
    SCOPED_TRACE(page.string());
    const PageCheck c = check(page);
    ASSERT_GE(c.images, 0) << "no probe result: the page did not load";
    EXPECT_EQ(static_cast<size_t>(c.images), imgTags(page));
    EXPECT_EQ(c.broken, "[]");
    EXPECT_EQ(c.errors, "[]");
    EXPECT_EQ(c.console, "");
  }
  EXPECT_GE(imgTags(out / "index.html"), 1u);
  EXPECT_GE(imgTags(out / "box_25mm" / "index.html"), 14u);  // sheet and twelve panels at least

  const fs::path shot = root_ / "index.png";
  const RunResult s = chromium({"--window-size=1280,900", "--screenshot=" + shot.string(),
                                "file://" + (out / "index.html").string()});
  ASSERT_EQ(s.code(), 0) << s.err;
  const cv::Mat image = cv::imread(shot.string());
  ASSERT_FALSE(image.empty()) << "no screenshot";
  EXPECT_EQ(image.cols, 1280);
  cv::Scalar mean, deviation;
  cv::meanStdDev(image, mean, deviation);
  EXPECT_GT(deviation[0], 10.0) << "a blank screenshot";
  const fs::path kept = fs::current_path() / "report-browser-index.png";
  fs::copy_file(shot, kept, fs::copy_options::overwrite_existing);
  std::cout << "screenshot: " << kept.string() << "\n";
}

}  // namespace
}  // namespace dk
