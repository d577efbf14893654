#pragma once
/// The mesh and scoring flags that every command scoring a plant shares (`score`,
/// `compare`): sample points, sides, receivers, and the file's frame.
#include <skyleaf/score/score.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace skyleaf::cli {

struct ScoreFlags {
  int samples = 1;
  std::string sides = "two";
  std::string receivers;
  std::string up = "z";
  std::string unit = "m";
  double north_deg = 0.0;
  std::optional<double> refine;  ///< --refine TOL: the adaptive sky
  bool periodic = false;         ///< --periodic: one tile of an infinite field
  std::optional<std::string> plot;  ///< --plot X,Y (m), with --periodic
};

/// Registers the flags on `app` (groups "Scoring" and "Mesh"), bound to `flags`.
void add_score_flags(CLI::App& app, ScoreFlags& flags);

/// Registers --periodic and --plot (`skyleaf score` only, without --weather).
void add_periodic_flags(CLI::App& app, ScoreFlags& flags);

/// The library's options from the flags. Throws InputError naming a bad flag.
ScoreOptions resolve_score_flags(const ScoreFlags& flags);

/// Throws InputError if any plant file does not exist.
void require_plant_files(const std::vector<std::string>& plants);

}  // namespace skyleaf::cli
