#include "app/report/report_object.h"

#include <new>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <system_error>

#include "app/figures/object_display.h"
#include "app/figures/sheet_panels.h"
#include "app/figures/view_axes.h"
#include "app/files/analysis_files.h"
#include "app/files/output_files.h"
#include "app/report/object_summary.h"
#include "app/report/report_pages.h"
#include "core/util/errors.h"
#include "render/image/image_io.h"

namespace dk {

namespace fs = std::filesystem;

namespace {

// Removes what an earlier run of this object wrote: a failure must not show old figures.
void removeEarlierOutputs(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) return;
  fs::remove(folder / kObjectStatusFile, error);  // first: from here on, not complete
  const std::regex ours(
      "(status\\.json|index\\.html|thumb\\.png|sheet\\.png|analysis\\.json|model\\.ply|"
      "turntable\\.(mp4|webp))(\\.tmp-[0-9]+)?");
  const std::regex image("[A-Za-z0-9-]+\\.png(\\.tmp-[0-9]+)?");
  // writeFileAtomically's NAME.tmp-PID, the turntable's .turntable.tmp-PID.mp4.
  const std::regex temporary(".*\\.tmp-[0-9]+|\\.turntable\\.tmp-[0-9]+\\.mp4");
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, ours) || std::regex_match(name, temporary)) {
      doomed.push_back(entry.path());
    }
  }
  for (const char* sub : {"panels", "candidates"})
    for (const auto& entry : fs::directory_iterator(folder / sub, error))
      if (std::regex_match(entry.path().filename().string(), image)) doomed.push_back(entry.path());
  for (const fs::path& path : doomed) fs::remove(path, error);
}

// thumb.png: the best grasp's first view (the input's when there is no grasp), without the
// panel's title, legend and notes, which would fill a small picture. Drawn at twice the size
// and area-averaged down.
EncodedFile thumbnail(const Analysis& analysis, const ViewAxes& axes, FigureRenderer& renderer,
                      int width) {
  const ObjectDisplay display = prepareObjectDisplay(analysis, axes);
  Panel panel = bestGraspPanel(analysis, display);
  if (panel.views.empty()) panel = inputPanel(analysis, display);
  if (panel.views.empty()) throw std::runtime_error("thumbnail: the panel has no view");
  const cv::Mat view = renderer.renderView(panel.views.front(), 2 * width, 2 * width);
  cv::Mat small;
  cv::resize(view, small, cv::Size(width, width), 0, 0, cv::INTER_AREA);
  return {"thumb.png", render::encodePng(small)};
}

void writeObjectFiles(const ObjectJob& job, const ObjectOptions& options,
                      std::unique_ptr<FigureRenderer>& renderer, ObjectStatus& status) {
  AnalysisOptions analysis_options = options.sheet.analysis;
  analysis_options.mesh_path = job.mesh;
  const Analysis analysis = analyze(analysis_options);
  if (!renderer) renderer = std::make_unique<FigureRenderer>();
  FigureOptions figures = options.sheet.figures;
  figures.axes = viewAxesFor(options.sheet.up_axis, "figures.up_axis");
  const SheetImages images = renderSheet(analysis, figures, *renderer);
  std::vector<EncodedFile> files = encodeSheet(images);
  files.insert(files.begin(), thumbnail(analysis, figures.axes, *renderer, options.thumbnail_px));
  writeAnalysisFiles(analysis, job.folder, options.sheet.per_node);
  writeSheetFiles(files, job.folder);
  writeObjectTurntable(analysis, options.turntable, options.sheet.up_axis, *renderer, job.folder);
  if (analysis.grasps.search.top.empty()) {
    status.error = "no force-closure grasp found";
  } else {
    status.ok = true;
  }
}

}  // namespace

bool isComplete(const ObjectJob& job, const ObjectOptions& options) {
  const std::optional<ObjectStatus> status = readObjectStatus(job.folder);
  std::error_code error;
  return status && status->ok && status->mesh_id == meshIdentity(job.mesh) &&
         status->options == options.fingerprint && status->version == DKGRASP_VERSION &&
         fs::is_regular_file(job.folder / "sheet.png", error);
}

ObjectStatus runObject(const ObjectJob& job, const ObjectOptions& options,
                       std::unique_ptr<FigureRenderer>& renderer) {
  ObjectStatus status;
  status.mesh = job.mesh;
  status.mesh_id = meshIdentity(job.mesh);
  status.options = options.fingerprint;
  status.version = DKGRASP_VERSION;
  try {
    removeEarlierOutputs(job.folder);
    ensureDirectory(job.folder);
    writeObjectFiles(job, options, renderer, status);
  } catch (const std::bad_alloc&) {
    status.error = "out of memory";
  } catch (const std::exception& e) {
    // InputError and OutputError name the file already; the rest say what failed.
    status.error = printableLine(e.what());
  }
  try {
    ensureDirectory(job.folder);
    writeFileAtomically(job.folder / "index.html",
                        objectPageHtml(summarizeObjectFolder(job.folder, status)));
    writeObjectStatus(job.folder, status);
  } catch (const std::exception& e) {
    status.ok = false;
    status.error = printableLine(e.what());
  }
  return status;
}

}  // namespace dk
