#include "tests/app/support/report_test_support.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>

#include "tests/app/support/run_binary.h"

namespace dk::test {

namespace fs = std::filesystem;

namespace {

std::string decodeLink(std::string link) {
  // Entities first (the page escapes & in attributes), then percent-encoding.
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [entity, text] : entities)
    for (size_t at; (at = link.find(entity)) != std::string::npos;)
      link.replace(at, std::strlen(entity), text);
  const size_t hash = link.find('#');
  if (hash != std::string::npos) link.resize(hash);
  std::string out;
  for (size_t i = 0; i < link.size(); ++i) {
    if (link[i] == '%' && i + 2 < link.size()) {
      out += static_cast<char>(std::strtol(link.substr(i + 1, 2).c_str(), nullptr, 16));
      i += 2;
    } else {
      out += link[i];
    }
  }
  return out;
}

}  // namespace

int RunResult::code() const { return status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

RunResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const fs::path& scratch, int seconds) {
  std::vector<std::string> argv = {"timeout", "-k", "5", std::to_string(seconds), program};
  argv.insert(argv.end(), args.begin(), args.end());
  RunResult r;
  const pid_t pid = spawnCaptured(argv, "", (scratch / "stdout.txt").string(),
                                  (scratch / "stderr.txt").string(), false, &r.err);
  if (pid < 0) return r;
  while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  r.out = readFile(scratch / "stdout.txt");
  r.err = readFile(scratch / "stderr.txt");
  return r;
}

RunResult runDkgrasp(const std::vector<std::string>& args, const fs::path& scratch, int seconds) {
  return runProgram(DKGRASP_BINARY, args, scratch, seconds);
}

pid_t startDkgrasp(const std::vector<std::string>& args, const fs::path& scratch) {
  std::vector<std::string> argv = {DKGRASP_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return spawnCaptured(argv, "", (scratch / "stdout.txt").string(),
                       (scratch / "stderr.txt").string(), true, nullptr);
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path freshTestDir(const std::string& suite) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       ("dkgrasp_" + suite + "_" + std::to_string(::getpid())) / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::vector<std::string> pageLinks(const fs::path& page) {
  const std::string text = readFile(page);
  const std::regex pattern = page.extension() == ".md" ? std::regex(R"(\]\(([^)\s]+)\))")
                                                       : std::regex(R"((?:href|src)="([^"]*)\")");
  std::vector<std::string> links;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) {
    const std::string link = (*it)[1].str();
    if (link.rfind("data:", 0) == 0) continue;  // the inline favicon
    links.push_back(decodeLink(link));
  }
  return links;
}

}  // namespace dk::test
