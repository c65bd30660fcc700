#include "app/commands/eval_command.h"

#include <cmath>
#include <iostream>
#include <memory>

#include "app/commands/analyze_command.h"
#include "app/figures/pr_curve_plot.h"
#include "app/files/eval_dataset.h"
#include "app/files/eval_json.h"
#include "app/files/json_text.h"
#include "app/files/output_files.h"
#include "render/image/image_io.h"

namespace dk {

int runEval(const EvalCommandOptions& options) {
  validate(options.eval);
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("dkgrasp-out") / "eval" : options.out_dir;
  const EvalDataset dataset = readEvalDataset(options.dataset);
  const EvalResult result = evaluateDataset(dataset, options.eval);

  render::TextRenderer text;
  const render::LinePlot plot = drawPrCurves(result, options.eval, text);
  const std::vector<unsigned char> png = render::encodePng(plot.image, render::PngMode::kCompact);
  const std::string json_text = dumpJson(evalToJson(result, options.eval));

  // Nothing is written before everything is computed and encoded.
  ensureDirectory(dir);
  writeFileAtomically(dir / "eval.json", json_text);
  writeFileAtomically(dir / "pr_curves.png",
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  for (const EvaluatedObject& e : result.objects)
    for (const std::string& w : e.warnings)
      std::cerr << printableLine("warning: " + e.mesh_path + ": " + w) << "\n";
  std::cout << (dir / "eval.json").string() << "\n";
  return 0;
}

void addEvalCommand(CommandLine& cli) {
  auto o = std::make_shared<EvalCommandOptions>();
  auto sweep = std::make_shared<std::string>("grid");
  CLI::App* command =
      cli.addCommand("eval",
                     "Precision/recall against ground-truth contact pairs and a sweep of a, b, c: "
                     "DIR/eval.json and DIR/pr_curves.png (docs/eval.md)",
                     [o, sweep] {
                       o->eval.sweep = *sweep == "axes" ? SweepMode::kAxes : SweepMode::kGrid;
                       return runEval(*o);
                     });
  command
      ->add_option("DATASET", o->dataset, "dataset manifest (JSON), or a folder with dataset.json")
      ->required();
  command->add_option("-o,--out", o->out_dir, "output folder (default: dkgrasp-out/eval)");
  cli.option(command, "eval.match.wave_front_order", "--match-order",
             o->eval.match.wave_front_order,
             "true positive: both points within this wave-front of their ground truth")
      ->capture_default_str();
  cli.option(command, "eval.grid_max", "--grid-max", o->eval.grid_max, "a, b, c run over [0, MAX]")
      ->capture_default_str();
  cli.option(command, "eval.grid_step", "--grid-step", o->eval.grid_step, "in steps of STEP")
      ->capture_default_str();
  command
      ->add_option("--sweep", *sweep,
                   "grid: every (a, b, c) combination; axes: one parameter at a time from "
                   "--a, --b, --c")
      ->check(CLI::IsMember({"grid", "axes"}))
      ->capture_default_str();
  addAnalysisFlags(cli, command, o->eval.analysis);
}

}  // namespace dk
