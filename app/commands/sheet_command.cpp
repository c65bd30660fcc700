#include "app/commands/sheet_command.h"

#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/files/analysis_files.h"
#include "app/files/output_files.h"

namespace dk {

void addSheetFlags(CommandLine& cli, CLI::App* command, SheetOptions& o,
                   std::filesystem::path& out_dir) {
  addOutputFolder(command, out_dir);
  cli.option(command, "figures.panel_size", "--size", o.figures.panel_size,
             "pixels per panel and candidate image, 128..8192")
      ->capture_default_str();
  cli.option(command, "figures.candidates", "--candidates", o.figures.candidates,
             "write candidates/rank-NN.png for the top K grasps (0: none)")
      ->capture_default_str();
  cli.option(command, "figures.up_axis", "--up", o.up_axis,
             "the object's up axis for the views: x, y, z, -x, -y, -z")
      ->capture_default_str();
  command->add_flag_function(
      "--no-timings", [&o](std::int64_t) { o.figures.timings = false; },
      "leave times out of the sheet header, so that sheet.png is byte-reproducible");
  command->add_flag("--per-node", o.per_node, "add per-node arrays to analysis.json");
  addAnalysisFlags(cli, command, o.analysis);
}

int runSheet(const SheetCommandOptions& command_options) {
  const SheetOptions& options = command_options.sheet;
  // Every option is checked before the analysis starts (pbrt style).
  validate(options.analysis);
  checkExportPoses(command_options.export_poses, options.analysis);
  FigureOptions figures = options.figures;
  figures.axes = viewAxesFor(options.up_axis, "figures.up_axis");
  validate(figures);
  const std::filesystem::path dir = command_options.out_dir.empty()
                                        ? defaultOutputDir(options.analysis.mesh_path)
                                        : command_options.out_dir;

  const Analysis analysis = analyze(options.analysis);
  FigureRenderer renderer;
  const SheetImages images = renderSheet(analysis, figures, renderer);
  const std::vector<EncodedFile> files = encodeSheet(images);

  // Nothing is written before everything is drawn.
  writeAnalysisFiles(analysis, dir, options.per_node);
  writeSheetFiles(files, dir);
  writeExportedPoses(command_options.export_poses, analysis);
  printWarnings(analysis);
  std::cout << (dir / "sheet.png").string() << "\n";
  return 0;
}

void addSheetCommand(CommandLine& cli) {
  auto options = std::make_shared<SheetCommandOptions>();
  CLI::App* command =
      cli.addCommand("sheet",
                     "Analyse a mesh and draw its figures: DIR/sheet.png, DIR/panels/NN-name.png, "
                     "DIR/candidates/rank-NN.png, DIR/analysis.json and DIR/model.ply",
                     [options] { return runSheet(*options); });
  addMeshArgument(cli, command, options->sheet.analysis.mesh_path)->required();
  addSheetFlags(cli, command, options->sheet, options->out_dir);
  addExportPosesFlag(command, options->export_poses);
}

}  // namespace dk
