// `dkgrasp batch` through the real binary: manifests (lines, comments, relative paths, a
// folder), shards that partition the manifest, shard pages merged into one, resuming after
// the run was killed, reruns with other options, and usage errors.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "app/commands/exit_codes.h"
#include "core/util/errors.h"
#include "tests/app/support/report_test_support.h"

namespace dk {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runDkgrasp;
using test::RunResult;

const std::string kBox = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";
const std::string kGarbage = std::string(DKGRASP_TEST_DATA) + "/bad/garbage.obj";

const std::vector<std::string> kSmall = {"--size",           "128", "--candidates",       "2",
                                         "--level",          "2",   "--turntable-frames", "8",
                                         "--turntable-size", "128"};

void writeText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool statusOk(const fs::path& folder) {
  const std::string text = readFile(folder / "status.json");
  if (text.empty()) return false;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  return j.is_object() && j.value("ok", false);
}

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::freshTestDir("batch");
    scratch_ = root_ / "scratch";
    fs::create_directories(scratch_);
  }
  void TearDown() override {
    std::error_code ignored;
    if (!HasFailure()) fs::remove_all(root_, ignored);
  }
  RunResult batch(const std::vector<std::string>& args, int seconds = 300) const {
    std::vector<std::string> all = {"batch"};
    all.insert(all.end(), args.begin(), args.end());
    return runDkgrasp(all, scratch_, seconds);
  }
  // "name\tpath" lines of `--list` for the given shard.
  std::vector<std::string> list(const fs::path& manifest, const std::string& shard) const {
    const RunResult r = batch(
        {manifest.string(), "-o", (root_ / "never").string(), "--list", "--shard", shard}, 60);
    EXPECT_EQ(r.code(), kExitOk) << r.err;
    EXPECT_FALSE(fs::exists(root_ / "never")) << "--list wrote something";
    return lines(r.out);
  }
  fs::path root_, scratch_;
};

TEST_F(BatchTest, ManifestLinesCommentsAndRelativePaths) {
  const fs::path manifest = root_ / "m" / "list.txt";
  writeText(manifest,
            "# objects for the test\n\n  a/box.stl  "
            "\r\n/abs/x.obj\r\n#b/skipped.obj\nsub/../b/box.off\n");
  const std::vector<std::string> got = list(manifest, "0/1");
  const std::string base = (root_ / "m").string();
  const std::vector<std::string> expected = {"box\t" + base + "/a/box.stl", "x\t/abs/x.obj",
                                             "box-2\t" + base + "/sub/../b/box.off"};
  EXPECT_EQ(got, expected);
}

TEST_F(BatchTest, FolderManifestTakesMeshFilesInNameOrder) {
  const fs::path folder = root_ / "meshes";
  for (const char* name : {"b.stl", "a.obj", "C.PLY", "notes.txt", "d.off.bak"})
    writeText(folder / name, "x");
  fs::create_directories(folder / "sub.obj");  // a folder, not a mesh
  const std::vector<std::string> got = list(folder, "0/1");
  const std::vector<std::string> expected = {"C\t" + (folder / "C.PLY").string(),
                                             "a\t" + (folder / "a.obj").string(),
                                             "b\t" + (folder / "b.stl").string()};
  EXPECT_EQ(got, expected);
}

TEST_F(BatchTest, ShardsPartitionTheManifest) {
  // Eleven entries with colliding stems: names are given over the whole manifest, so every
  // shard names an object as the whole run would.
  std::string text;
  for (int i = 0; i < 11; ++i)
    text += "dir" + std::to_string(i % 3) + "/mesh" + std::to_string(i % 4) + ".obj\n";
  const fs::path manifest = root_ / "list.txt";
  writeText(manifest, text);
  const std::vector<std::string> whole = list(manifest, "0/1");
  ASSERT_EQ(whole.size(), 11u);
  EXPECT_EQ(std::set<std::string>(whole.begin(), whole.end()).size(), 11u);
  EXPECT_EQ(list(manifest, "1/3"), list(manifest, "1/3")) << "not deterministic";
  for (int n : {2, 3, 13}) {  // 13: more shards than entries, some shards are empty
    std::multiset<std::string> seen;
    size_t smallest = whole.size(), largest = 0;
    for (int i = 0; i < n; ++i) {
      const std::vector<std::string> share =
          list(manifest, std::to_string(i) + "/" + std::to_string(n));
      seen.insert(share.begin(), share.end());
      smallest = std::min(smallest, share.size());
      largest = std::max(largest, share.size());
    }
    EXPECT_EQ(seen, std::multiset<std::string>(whole.begin(), whole.end())) << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n << " shards";
  }
}

TEST_F(BatchTest, ShardPagesMergeIntoOne) {
  const fs::path manifest = root_ / "list.txt";
  writeText(manifest, kBox + "\n" + kGarbage + "\n" + kGarbage + "\n");
  // Shards in folders of their own, then one page for all with links into both.
  auto shard = [&](const std::string& folder, const std::string& which) {
    std::vector<std::string> args = {manifest.string(), "-o", (root_ / folder).string(), "--shard",
                                     which};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    return batch(args);
  };
  const RunResult s0 = shard("d0", "0/2");
  const RunResult s1 = shard("d1", "1/2");
  EXPECT_EQ(s0.code(), kExitPartial) << s0.err;  // box_25mm and garbage-2
  EXPECT_EQ(s1.code(), kExitPartial) << s1.err;  // garbage
  EXPECT_TRUE(fs::is_regular_file(root_ / "d0" / "index-shard-0-of-2.html"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "d0" / "report-shard-0-of-2.md"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "d1" / "index-shard-1-of-2.html"));
  EXPECT_TRUE(fs::is_directory(root_ / "d0" / "box_25mm"));
  EXPECT_TRUE(fs::is_directory(root_ / "d0" / "garbage-2"));
  EXPECT_TRUE(fs::is_directory(root_ / "d1" / "garbage"));
  const std::string shard0 = readFile(root_ / "d0" / "index-shard-0-of-2.html");
  EXPECT_NE(shard0.find("box_25mm/sheet.png"), std::string::npos);
  EXPECT_EQ(shard0.find("id=\"object-garbage\""), std::string::npos) << "shard 1's object";

  const fs::path all = root_ / "all";
  const RunResult m = runDkgrasp(
      {"report", "--merge", (root_ / "d0").string(), (root_ / "d1").string(), "-o", all.string()},
      scratch_, 60);
  EXPECT_EQ(m.code(), kExitPartial) << m.err;  // it lists failed objects
  EXPECT_EQ(m.out, (all / "index.html").string() + "\n");
  const std::string html = readFile(all / "index.html");
  for (const char* id : {"object-box_25mm", "object-garbage", "object-garbage-2"})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  for (const fs::path& page : {all / "index.html", all / "report.md"}) {
    const std::vector<std::string> links = test::pageLinks(page);
    EXPECT_NE(std::find(links.begin(), links.end(), "../d0/box_25mm/sheet.png"), links.end())
        << readFile(page);
    for (const std::string& link : links) {
      if (!link.empty()) {
        EXPECT_TRUE(fs::is_regular_file(all / link)) << page << ": " << link;
      }
    }
  }
}

TEST_F(BatchTest, ResumesAfterAKill) {
  // Six objects (the same box under six names) in two workers; kill everything as soon as
  // the first is complete, then run again.
  std::string text;
  for (int i = 0; i < 6; ++i) text += kBox + "\n";
  const fs::path manifest = root_ / "list.txt";
  writeText(manifest, text);
  const fs::path out = root_ / "out";
  std::vector<std::string> args = {"batch", manifest.string(), "-o", out.string(), "--jobs", "2"};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  const std::vector<std::string> names = {"box_25mm",   "box_25mm-2", "box_25mm-3",
                                          "box_25mm-4", "box_25mm-5", "box_25mm-6"};

  const pid_t pid = test::startDkgrasp(args, scratch_);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  auto completeNow = [&] {
    std::set<std::string> done;
    for (const std::string& n : names)
      if (statusOk(out / n)) done.insert(n);
    return done;
  };
  int status = 0;
  bool exited = false;
  while (completeNow().empty() && std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(-pid, SIGKILL);
  if (!exited) ::waitpid(pid, &status, 0);
  ASSERT_FALSE(exited) << "the batch ended before it was killed: "
                       << readFile(scratch_ / "stderr.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // workers die with the group
  const std::set<std::string> done = completeNow();
  ASSERT_FALSE(done.empty()) << "timed out";
  ASSERT_LT(done.size(), names.size()) << "every object was complete before the kill";

  // sheet.png of every complete object: inode and modification time, both kept by a skip.
  auto identity = [&](const std::string& n) {
    struct stat st {};
    EXPECT_EQ(::stat((out / n / "sheet.png").c_str(), &st), 0) << n;
    return std::tuple<ino_t, time_t, long>(st.st_ino, st.st_mtim.tv_sec, st.st_mtim.tv_nsec);
  };
  std::map<std::string, std::tuple<ino_t, time_t, long>> before;
  for (const std::string& n : done) before[n] = identity(n);

  const RunResult again = runDkgrasp(args, scratch_);
  ASSERT_EQ(again.code(), kExitOk) << again.err;
  EXPECT_NE(again.err.find(std::to_string(done.size()) + " skipped"), std::string::npos)
      << again.err;
  EXPECT_EQ(completeNow().size(), names.size());
  for (const auto& [n, was] : before) EXPECT_EQ(identity(n), was) << n << " was written again";
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
        << "left behind: " << e.path();
  const std::string html = readFile(out / "index.html");
  for (const std::string& n : names) EXPECT_NE(html.find("object-" + n + "\""), std::string::npos);
}

TEST_F(BatchTest, AWorkerThatDiesCostsOnlyItsObject) {
  // One worker; kill it while it works on the first object: a new worker does the rest, the
  // first object is listed as failed with the reason, and a rerun completes it.
  std::string text;
  for (int i = 0; i < 3; ++i) text += kBox + "\n";
  const fs::path manifest = root_ / "list.txt";
  writeText(manifest, text);
  const fs::path out = root_ / "out";
  std::vector<std::string> args = {"batch", manifest.string(), "-o", out.string(), "--jobs", "1"};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  const pid_t pid = test::startDkgrasp(args, scratch_);
  ASSERT_GT(pid, 0);
  // The worker makes the object's folder when it starts on it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "box_25mm") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const std::string children =
      readFile("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::istringstream ids(children);
  pid_t worker = 0;
  ASSERT_TRUE(ids >> worker) << "no worker process found";
  ASSERT_FALSE(statusOk(out / "box_25mm")) << "the first object finished before the kill";
  ::kill(worker, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << readFile(scratch_ / "stderr.txt");
  EXPECT_EQ(WEXITSTATUS(status), kExitPartial) << readFile(scratch_ / "stderr.txt");
  EXPECT_FALSE(statusOk(out / "box_25mm"));
  const nlohmann::json failed = nlohmann::json::parse(readFile(out / "box_25mm" / "status.json"));
  EXPECT_NE(failed.at("error").get<std::string>().find("killed by signal 9"), std::string::npos)
      << failed.dump();
  EXPECT_TRUE(statusOk(out / "box_25mm-2"));
  EXPECT_TRUE(statusOk(out / "box_25mm-3"));
  EXPECT_NE(readFile(out / "index.html").find("killed by signal 9"), std::string::npos);

  const RunResult again = runDkgrasp(args, scratch_);
  EXPECT_EQ(again.code(), kExitOk) << again.err;
  EXPECT_NE(again.err.find("2 skipped (complete), 1 run, 0 failed"), std::string::npos)
      << again.err;
  EXPECT_TRUE(statusOk(out / "box_25mm"));
}

TEST_F(BatchTest, RerunsSkipCompleteObjectsRetryFailedOnesAndRedoOnOtherOptions) {
  const fs::path manifest = root_ / "list.txt";
  writeText(manifest, kBox + "\n" + kGarbage + "\n");
  const fs::path out = root_ / "out";
  std::vector<std::string> args = {manifest.string(), "-o", out.string()};
  args.insert(args.end(), kSmall.begin(), kSmall.end());

  const RunResult first = batch(args);
  EXPECT_EQ(first.code(), kExitPartial) << first.err;
  EXPECT_NE(first.err.find("0 skipped (complete), 2 run, 1 failed"), std::string::npos)
      << first.err;
  EXPECT_TRUE(fs::is_regular_file(out / "box_25mm" / "candidates" / "rank-02.png"));

  const RunResult second = batch(args);
  EXPECT_EQ(second.code(), kExitPartial) << second.err;
  EXPECT_NE(second.err.find("1 skipped (complete), 1 run, 1 failed"), std::string::npos)
      << second.err;

  std::vector<std::string> other = args;
  *(std::find(other.begin(), other.end(), "--candidates") + 1) = "1";
  const RunResult third = batch(other);
  EXPECT_EQ(third.code(), kExitPartial) << third.err;
  EXPECT_NE(third.err.find("0 skipped (complete), 2 run"), std::string::npos) << third.err;
  EXPECT_TRUE(fs::is_regular_file(out / "box_25mm" / "candidates" / "rank-01.png"));
  EXPECT_FALSE(fs::exists(out / "box_25mm" / "candidates" / "rank-02.png"));
}

TEST_F(BatchTest, UsageAndInputErrors) {
  const fs::path manifest = root_ / "list.txt";
  writeText(manifest, kBox + "\n");
  const std::string out = (root_ / "out").string();
  for (const char* shard : {"2/2", "x", "1/0", "-1/2", "1/", "/2", "1/2/3"}) {
    const RunResult r = batch({manifest.string(), "-o", out, "--shard", shard}, 60);
    EXPECT_EQ(r.code(), kExitUsage) << shard << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  const RunResult jobs = batch({manifest.string(), "-o", out, "--jobs", "0"}, 60);
  EXPECT_EQ(jobs.code(), kExitUsage) << jobs.err;
  const RunResult missing = batch({(root_ / "missing.txt").string(), "-o", out}, 60);
  EXPECT_EQ(missing.code(), kExitBadInput) << missing.err;
  writeText(root_ / "empty.txt", "# nothing\n\n");
  const RunResult empty = batch({(root_ / "empty.txt").string(), "-o", out}, 60);
  EXPECT_EQ(empty.code(), kExitBadInput) << empty.err;
  EXPECT_NE(empty.err.find("lists no mesh"), std::string::npos) << empty.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace dk
