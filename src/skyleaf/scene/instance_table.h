#pragma once
/// Instance tables: where the copies of one scene mesh stand (docs/scene.md). CSV with a
/// header naming x and y (metres) and optionally z (metres) and rot_deg (about +z,
/// counter-clockwise seen from above), one row per copy.
#include "skyleaf/core/math.h"

#include <cstddef>
#include <string>
#include <vector>

namespace skyleaf {

struct SceneInstance {
  Vec3 offset_m{0.0};        ///< added after the rotation
  double rotate_z_deg = 0.0;  ///< about the mesh's (transformed) origin
  std::size_t line = 0;       ///< 1-based line of the table, 0 for the implicit single copy
};

/// Parses instance-table text standing for file `name`. InputError "<name>:<line>:<column>: …"
/// for an unknown or repeated column, a missing x or y column, a row with a different
/// number of cells, a cell that is not a finite number, or no row at all.
std::vector<SceneInstance> parse_instance_table(const std::string& text, const std::string& name);

/// Reads and parses the table at `path` (InputError if it cannot be opened).
std::vector<SceneInstance> read_instance_table(const std::string& path);

}  // namespace skyleaf
