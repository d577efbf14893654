#pragma once
/// The subcommand table: each cmd_*.cpp defines one add_* that registers its options
/// on a CLI11 subcommand and sets the action that runs after parsing.
#include "cli.h"

#include <CLI/CLI.hpp>

namespace skyleaf::cli {

void add_sun_command(CLI::App& app, Command& command);
void add_sky_command(CLI::App& app, Command& command);
void add_score_command(CLI::App& app, Command& command);
void add_generate_command(CLI::App& app, Command& command);
void add_compare_command(CLI::App& app, Command& command);
void add_batch_command(CLI::App& app, Command& command);
void add_merge_command(CLI::App& app, Command& command);
void add_study_command(CLI::App& app, Command& command);

}  // namespace skyleaf::cli
