// `skyleaf merge`: the outputs of several batch runs (shards) joined into one table.
#include "commands.h"

#include <skyleaf/batch/merge_tables.h>

#include <memory>

namespace skyleaf::cli {

void add_merge_command(CLI::App& app, Command& command) {
  struct MergeArgs {
    std::vector<std::string> inputs;
    std::string output;
    bool quiet = false;
  };
  auto args = std::make_shared<MergeArgs>();
  CLI::App* sub = app.add_subcommand("merge", "join 'skyleaf batch' output folders (shards) into one leaves table");
  sub->add_option("inputs", args->inputs, "batch output folders")->required();
  sub->add_option("-o,--output", args->output, "merged folder (leaves.csv, failures.csv, batch.json)")->required();
  sub->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  sub->callback([args, &command] {
    command.action = [args](std::ostream&, std::ostream& err) {
      const MergeReport r = merge_batch_outputs(args->inputs, args->output);
      if (!args->quiet)
        err << "skyleaf merge: " << r.inputs << " inputs, " << r.rows << " rows (" << r.complete << " complete, "
            << r.failed << " failed), " << r.leaves << " leaves; wrote " << args->output << "/leaves.csv\n";
      for (const std::string& run : r.runs_merged)
        if (!args->quiet) err << "  joined the parts of weather run " << run << " into " << args->output << "/rows/" << run << "/\n";
      for (const std::string& run : r.runs_incomplete) err << "skyleaf merge: weather run " << run << "; not joined\n";
    };
  });
}

}  // namespace skyleaf::cli
