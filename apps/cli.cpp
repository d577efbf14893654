#include "cli.h"

#include "commands.h"

#include <skyleaf/core/error.h>
#include <skyleaf/core/version.h>

#include <CLI/CLI.hpp>

namespace skyleaf::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"skyleaf: how much light every leaf of a plant receives", "skyleaf"};
  app.set_version_flag("--version", std::string("skyleaf ") + skyleaf_version());
  app.require_subcommand(1);
  Command command;
  add_sun_command(app, command);
  add_sky_command(app, command);
  add_score_command(app, command);
  add_generate_command(app, command);
  add_compare_command(app, command);
  add_batch_command(app, command);
  add_merge_command(app, command);
  add_study_command(app, command);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    out << "skyleaf " << skyleaf_version() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    err << "skyleaf: " << e.what() << "\n";
    if (const CLI::App* sub = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front())
      err << "run 'skyleaf " << sub->get_name() << " --help' for its options\n";
    else
      err << "run 'skyleaf --help' for the subcommands\n";
    return kExitBadInput;
  }
  try {
    if (command.action) command.action(out, err);
    return kExitOk;
  } catch (const InputError& e) {
    err << "skyleaf: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "skyleaf: " << e.what() << "\n";
    return kExitFailure;
  }
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return run(args, out, err);
}

}  // namespace skyleaf::cli
