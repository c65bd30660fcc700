#include "app/commands/run_command.h"

#include <memory>
#include <system_error>
#include <vector>

#include "app/commands/analyze_command.h"
#include "app/commands/sheet_command.h"
#include "core/util/errors.h"

namespace dk {

std::filesystem::path findBundledSample(const std::string& name) {
  std::vector<std::filesystem::path> places;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    places.push_back(exe.parent_path() / ".." / ".." / "samples");
    places.push_back(exe.parent_path() / ".." / "share" / "dkgrasp" / "samples");
  }
  places.push_back(DKGRASP_SAMPLES_DIR);
  std::string looked;
  for (const std::filesystem::path& place : places) {
    const std::filesystem::path candidate = (place / name).lexically_normal();
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
    looked += (looked.empty() ? "" : ", ") + place.lexically_normal().string();
  }
  throw InputError(name,
                   "bundled sample not found (looked in " + looked + "); give a MESH to run on");
}

void addRunCommand(CommandLine& cli) {
  auto options = std::make_shared<SheetCommandOptions>();
  CLI::App* command =
      cli.addCommand("run",
                     std::string("The whole job: analyse MESH (default: the bundled sample ") +
                         kBundledSample + ") and draw its figures, as `sheet` does",
                     [options] {
                       SheetCommandOptions o = *options;
                       if (o.sheet.analysis.mesh_path.empty())
                         o.sheet.analysis.mesh_path = findBundledSample(kBundledSample).string();
                       return runSheet(o);
                     });
  cli.bind(
      command, "mesh_path",
      command->add_option("MESH", options->sheet.analysis.mesh_path,
                          std::string("input mesh (default: the bundled ") + kBundledSample + ")"));
  addSheetFlags(cli, command, options->sheet, options->out_dir);
  addExportPosesFlag(command, options->export_poses);
}

}  // namespace dk
