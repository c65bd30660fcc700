#include "app/report/report_run.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <system_error>

#include "app/files/output_files.h"
#include "app/jobs/process_memory.h"
#include "app/jobs/worker_pool.h"
#include "app/report/object_names.h"
#include "app/report/object_summary.h"
#include "app/report/report_pages.h"
#include "core/util/errors.h"

namespace dk {

namespace fs = std::filesystem;

namespace {

// One write(2) per line, so that lines of parallel workers do not interleave.
void logLine(const std::string& line) {
  const std::string text = printableLine(line) + "\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text.data(), text.size());
}

std::string failureLine(const ObjectStatus& status) {
  // Loader errors start with the file name already.
  const bool named = status.error.rfind(status.mesh + ":", 0) == 0;
  return "dkgrasp: " + (named ? status.error : status.mesh + ": " + status.error);
}

// Every worker would otherwise start one OpenMP thread per core.
void shareCores(int workers) {
  if (std::getenv("OMP_NUM_THREADS") == nullptr)
    omp_set_num_threads(std::max(1, omp_get_num_procs() / std::max(1, workers)));
}

void runObjects(const std::vector<ObjectJob>& jobs, const ReportRunOptions& options) {
  const int workers = static_cast<int>(std::min<size_t>(jobs.size(), std::max(1, options.jobs)));
  const std::vector<std::string> ended =
      runInWorkers(jobs.size(), options.jobs, [&](WorkQueue& queue, int /*worker*/) {
        shareCores(workers);
        std::unique_ptr<FigureRenderer> renderer;  // one per worker, reused for every object
        while (const std::optional<size_t> i = queue.next()) {
          const auto start = std::chrono::steady_clock::now();
          const ObjectStatus status = runObject(jobs[*i], options.object, renderer);
          if (!status.ok) logLine(failureLine(status));
          if (options.verbose) {
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const ProcessMemory memory = processMemory();
            char line[256];
            std::snprintf(
                line, sizeof line, "[%zu/%zu] %s: %s, %.2f s, VmRSS %.1f MiB, VmHWM %.1f MiB",
                *i + 1, jobs.size(), jobs[*i].folder.filename().c_str(),
                status.ok ? "ok" : "failed", seconds, memory.resident_mib, memory.peak_mib);
            logLine(std::string("dkgrasp: ") + line + " (pid " + std::to_string(::getpid()) + ")");
          }
        }
      });
  std::string why;
  for (const std::string& e : ended) {
    logLine("dkgrasp: " + e);
    why += (why.empty() ? "" : "; ") + e;
  }
  // An object whose worker died has no status: say so in its folder, so that every page lists it.
  for (const ObjectJob& job : jobs) {
    if (readObjectStatus(job.folder)) continue;
    ObjectStatus status;
    status.mesh = job.mesh;
    status.mesh_id = meshIdentity(job.mesh);
    status.options = options.object.fingerprint;
    status.version = DKGRASP_VERSION;
    status.error = "no result: " + (why.empty() ? std::string("the worker stopped") : why);
    logLine(failureLine(status));
    ensureDirectory(job.folder);
    writeObjectStatus(job.folder, status);
  }
}

bool finish(const std::vector<ObjectSummary>& objects, const fs::path& page_dir,
            const std::string& html_name, const std::string& markdown_name) {
  writeReportPages(objects, page_dir, html_name, markdown_name);
  std::cout << (page_dir / html_name).string() << "\n";
  const bool failed = std::any_of(objects.begin(), objects.end(),
                                  [](const ObjectSummary& o) { return !o.status.ok; });
  return !failed;
}

}  // namespace

bool runReport(const std::vector<std::string>& mesh_paths, const std::vector<size_t>& positions,
               const ReportRunOptions& options) {
  const std::vector<std::string> names = objectFolderNames(mesh_paths);
  ensureDirectory(options.out_dir);
  std::vector<ObjectJob> share, to_run;
  for (const size_t p : positions)
    share.push_back({mesh_paths.at(p), options.out_dir / names.at(p)});
  for (const ObjectJob& job : share) {
    if (options.skip_complete && isComplete(job, options.object)) continue;
    std::error_code error;
    fs::remove(job.folder / kObjectStatusFile, error);  // from now on: not done
    to_run.push_back(job);
  }
  runObjects(to_run, options);

  std::vector<ObjectSummary> objects;
  size_t failed = 0;
  for (const ObjectJob& job : share) {
    ObjectStatus status;
    if (const std::optional<ObjectStatus> read = readObjectStatus(job.folder)) status = *read;
    objects.push_back(summarizeObjectFolder(job.folder, status));
    failed += status.ok ? 0 : 1;
  }
  std::sort(objects.begin(), objects.end(),
            [](const ObjectSummary& a, const ObjectSummary& b) { return a.name < b.name; });
  logLine("dkgrasp: " + std::to_string(share.size()) +
          " objects: " + std::to_string(share.size() - to_run.size()) + " skipped (complete), " +
          std::to_string(to_run.size()) + " run, " + std::to_string(failed) + " failed");
  return finish(objects, options.out_dir, options.html_name, options.markdown_name);
}

bool mergeReports(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  std::vector<ObjectSummary> objects;
  for (const fs::path& dir : dirs) {
    std::error_code error;
    if (!fs::is_directory(dir, error)) throw InputError(dir.string(), "not a folder");
    std::vector<ObjectSummary> found = readObjectFolders(dir);
    objects.insert(objects.end(), found.begin(), found.end());
  }
  std::stable_sort(objects.begin(), objects.end(),
                   [](const ObjectSummary& a, const ObjectSummary& b) { return a.name < b.name; });
  return finish(objects, out_dir, "index.html", "report.md");
}

}  // namespace dk
