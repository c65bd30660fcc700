#include "app/commands/command_line.h"

#include <iostream>
#include <new>

#include "app/commands/exit_codes.h"
#include "app/commands/usage_error.h"
#include "app/files/output_files.h"

namespace dk {

CommandLine::CommandLine()
    : app_("dkgrasp: two-finger grasps from Direction Kernels (Adán et al. 2013)") {
  app_.set_version_flag("--version", std::string("dkgrasp ") + DKGRASP_VERSION);
  app_.require_subcommand(1);
}

CLI::App* CommandLine::addCommand(const std::string& name, const std::string& description,
                                  std::function<int()> action) {
  CLI::App* command = app_.add_subcommand(name, description);
  command->callback([this, action = std::move(action)] { chosen_ = action; });
  return command;
}

CLI::Option* CommandLine::bind(CLI::App* command, const std::string& field, CLI::Option* option) {
  flags_[{command, field}] = option->get_name();
  return option;
}

std::string CommandLine::message(const CLI::App* command, const OptionError& error) const {
  const auto flag = flags_.find({command, error.field()});
  return flag == flags_.end() ? error.what() : OptionError::joined(flag->second, error.problem());
}

int CommandLine::run(int argc, char** argv) {
  auto fail = [](const std::string& message, int code) {
    std::cerr << "dkgrasp: " << printableLine(message) << "\n";
    return code;
  };
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app_.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see --help)", kExitUsage);
  }
  const std::vector<CLI::App*> chosen = app_.get_subcommands();
  try {
    return chosen_ ? chosen_() : kExitUsage;
  } catch (const OptionError& e) {
    return fail(message(chosen.empty() ? nullptr : chosen.front(), e), kExitUsage);
  } catch (const UsageError& e) {
    return fail(e.what(), kExitUsage);
  } catch (const InputError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const OutputError& e) {
    return fail(e.what(), kExitOutput);
  } catch (const std::bad_alloc&) {
    return fail("out of memory", kExitInternal);
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what(), kExitInternal);
  }
}

CLI::Option* addMeshArgument(CommandLine& cli, CLI::App* command, std::string& mesh_path) {
  return cli.bind(command, "mesh_path",
                  command->add_option("MESH", mesh_path, "input mesh (OBJ, STL, PLY, OFF, ...)"));
}

CLI::Option* addOutputFolder(CLI::App* command, std::filesystem::path& out_dir) {
  return command->add_option("-o,--out", out_dir,
                             "output folder (default: dkgrasp-out/<mesh name>)");
}

}  // namespace dk
