#include "app/commands/sheet_command.h"

#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/files/analysis_files.h"
#include "app/files/output_files.h"

namespace dk {

void addSheetFlags(CLI::App& command, SheetOptions& o, std::filesystem::path& out_dir) {
  command.add_option("-o,--out", out_dir, "output folder (default: dkgrasp-out/<mesh name>)");
  command
      .add_option("--size", o.figures.panel_size, "pixels per panel and candidate image, 128..8192")
      ->capture_default_str();
  command
      .add_option("--candidates", o.figures.candidates,
                  "write candidates/rank-NN.png for the top K grasps (0: none)")
      ->capture_default_str();
  command.add_option("--up", o.up_axis, "the object's up axis for the views: x, y, z, -x, -y, -z")
      ->capture_default_str();
  command.add_flag_function(
      "--no-timings", [&o](std::int64_t) { o.figures.timings = false; },
      "leave times out of the sheet header, so that sheet.png is byte-reproducible");
  command.add_flag("--per-node", o.per_node, "add per-node arrays to analysis.json");
  addAnalysisFlags(command, o.analysis);
}

int runSheet(const SheetCommandOptions& command_options) {
  const SheetOptions& options = command_options.sheet;
  // Every option is checked before the analysis starts (pbrt style).
  validate(options.analysis);
  FigureOptions figures = options.figures;
  figures.axes = viewAxesFor(options.up_axis);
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
  printWarnings(analysis);
  std::cout << (dir / "sheet.png").string() << "\n";
  return 0;
}

void addSheetCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<SheetCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "sheet",
      "Analyse a mesh and draw its figures: DIR/sheet.png, DIR/panels/NN-name.png, "
      "DIR/candidates/rank-NN.png, DIR/analysis.json and DIR/model.ply");
  command
      ->add_option("MESH", options->sheet.analysis.mesh_path,
                   "input mesh (OBJ, STL, PLY, OFF, ...)")
      ->required();
  addSheetFlags(*command, options->sheet, options->out_dir);
  command->callback([options, &run] { run = [options] { return runSheet(*options); }; });
}

}  // namespace dk
