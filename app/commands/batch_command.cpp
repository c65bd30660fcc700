#include "app/commands/batch_command.h"

#include <iostream>
#include <memory>

#include "app/commands/exit_codes.h"
#include "app/commands/report_command.h"
#include "app/report/manifest.h"
#include "app/report/object_names.h"
#include "app/report/report_run.h"

namespace dk {

std::pair<std::string, std::string> shardPageNames(int index, int count) {
  if (count == 1) return {"index.html", "report.md"};
  const std::string suffix = "-shard-" + std::to_string(index) + "-of-" + std::to_string(count);
  return {"index" + suffix + ".html", "report" + suffix + ".md"};
}

void addBatchCommand(CommandLine& cli) {
  struct Inputs {
    ReportRunOptions run;
    std::string manifest;
    std::string shard = "0/1";
    bool list = false;
    const CLI::App* command = nullptr;  ///< for the fingerprint of the flags given
  };
  auto inputs = std::make_shared<Inputs>();
  CLI::App* command = cli.addCommand(
      "batch",
      "Run a report over a manifest (a file of mesh paths, or a folder of meshes), skipping "
      "objects whose outputs are complete; --shard i/N takes a deterministic 1/N of it",
      [inputs] {
        ReportRunOptions& o = inputs->run;
        o.skip_complete = true;
        const Shard shard = parseShard(inputs->shard);
        const std::vector<std::string> meshes = readManifest(inputs->manifest);
        prepareReport(*inputs->command, o, meshes.front());
        const std::vector<size_t> positions = shardPositions(meshes.size(), shard);
        if (inputs->list) {
          const std::vector<std::string> names = objectFolderNames(meshes);
          for (const size_t p : positions) std::cout << names[p] << "\t" << meshes[p] << "\n";
          return static_cast<int>(kExitOk);
        }
        std::tie(o.html_name, o.markdown_name) = shardPageNames(shard.index, shard.count);
        return static_cast<int>(runReport(meshes, positions, o) ? kExitOk : kExitPartial);
      });
  inputs->command = command;
  command
      ->add_option("MANIFEST", inputs->manifest,
                   "a text file with one mesh path a line ('#' comments; relative to the "
                   "file), or a folder whose mesh files are taken in name order")
      ->required();
  addReportFlags(cli, command, inputs->run);
  cli.option(command, "batch.shard", "--shard", inputs->shard,
             "take the entries at positions p (0-based) with p mod N = i")
      ->capture_default_str()
      ->group("Running");
  command
      ->add_flag("--list", inputs->list,
                 "print this shard's objects (folder name, tab, mesh path) and stop")
      ->group("Running");
}

}  // namespace dk
