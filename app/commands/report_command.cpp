#include "app/commands/report_command.h"

#include <memory>

#include "app/commands/exit_codes.h"
#include "app/commands/sheet_command.h"
#include "app/commands/usage_error.h"
#include "core/util/errors.h"

namespace dk {

namespace {

// Options that decide how a run goes but not what it writes for an object.
constexpr const char* kRunGroup = "Running";

void validateRun(const ReportRunOptions& o) {
  if (o.jobs < 1 || o.jobs > 256)
    throw UsageError("--jobs must be in [1, 256], got " + std::to_string(o.jobs));
  if (o.object.thumbnail_px < 16) throw UsageError("the thumbnail must be >= 16 pixels wide");
}

}  // namespace

void addReportFlags(CommandLine& cli, CLI::App* command, ReportRunOptions& o) {
  addSheetFlags(cli, command, o.object.sheet, o.out_dir);
  command->get_option("--out")
      ->required()
      ->description("output folder: objects in DIR/<name>/, pages in DIR/")
      ->group(kRunGroup);
  command->add_option("--jobs,-j", o.jobs, "objects in parallel (worker processes), 1..256")
      ->capture_default_str()
      ->group(kRunGroup);
  command->add_flag("--verbose,-v", o.verbose, "one line per object: time, VmRSS and VmHWM")
      ->group(kRunGroup);
  ObjectTurntableOptions& t = o.object.turntable;
  cli.option(command, "turntable.frames", "--turntable-frames", t.frames,
             "turntable frames per turn (0: none)")
      ->capture_default_str();
  cli.option(command, "turntable.size", "--turntable-size", t.size, "turntable pixels (square)")
      ->capture_default_str();
  cli.option(command, "turntable.layers", "--turntable-layers", t.layers,
             "turntable layers, comma-separated (default: the turntable's)")
      ->delimiter(',');
}

void prepareReport(const CLI::App& command, ReportRunOptions& o, const std::string& first_mesh) {
  validateRun(o);
  AnalysisOptions analysis = o.object.sheet.analysis;
  analysis.mesh_path = first_mesh.empty() ? std::string("-") : first_mesh;
  validate(analysis);
  FigureOptions figures = o.object.sheet.figures;
  figures.axes = viewAxesFor(o.object.sheet.up_axis, "figures.up_axis");
  validate(figures);
  validate(o.object.turntable);
  // Every flag given, in registration order: a rerun with other options redoes the objects.
  std::string fingerprint;
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() == 0 || option->get_group() == kRunGroup || option->get_positional() ||
        option->get_name() == "--help")
      continue;
    fingerprint += option->get_name() + "=";
    for (const std::string& value : option->results()) fingerprint += value + ",";
    fingerprint += ";";
  }
  o.object.fingerprint = fingerprint;
}

void addReportCommand(CommandLine& cli) {
  struct Inputs {
    ReportRunOptions run;
    std::vector<std::string> meshes;
    std::vector<std::filesystem::path> merge;
    const CLI::App* command = nullptr;  ///< for the fingerprint of the flags given
  };
  auto inputs = std::make_shared<Inputs>();
  CLI::App* command = cli.addCommand(
      "report",
      "Analyse and draw several meshes: DIR/<name>/ with each object's sheet, panels, "
      "turntable and analysis.json, and DIR/index.html and DIR/report.md listing them all",
      [inputs] {
        if (!inputs->merge.empty()) {
          if (!inputs->meshes.empty())
            throw UsageError("report: give MESH... or --merge DIR..., not both");
          return static_cast<int>(mergeReports(inputs->merge, inputs->run.out_dir) ? kExitOk
                                                                                   : kExitPartial);
        }
        if (inputs->meshes.empty())
          throw UsageError("report: MESH is required (or --merge DIR...)");
        prepareReport(*inputs->command, inputs->run, inputs->meshes.front());
        std::vector<size_t> all(inputs->meshes.size());
        for (size_t i = 0; i < all.size(); ++i) all[i] = i;
        return static_cast<int>(runReport(inputs->meshes, all, inputs->run) ? kExitOk
                                                                            : kExitPartial);
      });
  inputs->command = command;
  command->add_option("MESH", inputs->meshes, "input meshes (OBJ, STL, PLY, OFF, ...)");
  command
      ->add_option("--merge", inputs->merge,
                   "write only the pages, for the object folders already in these DIRs "
                   "(e.g. the shards of a batch)")
      ->group(kRunGroup);
  addReportFlags(cli, command, inputs->run);
}

}  // namespace dk
