#pragma once
/// CARIBU's inputs on `skyleaf score` (docs/caribu.md): a `.can` plant file, `--light
/// FILE` for the sky and `--pattern FILE` for the periodic tile. The formats are read by
/// the caribu layer; this only routes flags and files to it.
#include <skyleaf/score/can_plant.h>
#include <skyleaf/score/score.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace skyleaf::cli {

struct CaribuFlags {
  std::string light;    ///< --light FILE.light
  std::string pattern;  ///< --pattern FILE.8
};

/// Registers --light and --pattern on `skyleaf score`.
void add_caribu_flags(CLI::App& app, CaribuFlags& flags);

/// Applies --pattern to `options` (the tile's period, in --unit) and checks the flags'
/// conflicts: --light against --sky and the sky flags, --pattern against --periodic and
/// --plot, .can files against --up and --north-deg. InputError naming the flag.
void resolve_caribu_flags(const CaribuFlags& flags, const std::vector<std::string>& plants, const CLI::App& app,
                          ScoreOptions& options);

/// The sky of --light, if given.
std::optional<SkySource> caribu_sky(const CaribuFlags& flags);

}  // namespace skyleaf::cli
