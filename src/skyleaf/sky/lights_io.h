#pragma once
/// The lights file, `lights.csv`: columns id,kind,dx,dy,dz,excitance_w_m2,solid_angle_sr,
/// directions in the ENU world frame toward the light. Lines starting with `#` are
/// comments; in relative mode one says the excitance column is in units of Lz.
#include "skyleaf/sky/light.h"

#include <string>
#include <vector>

namespace skyleaf {

struct LightsFile {
  std::vector<Light> lights;
  bool relative = false;  ///< excitances in units of Lz (the paper's relative mode)
};

/// The file's text: comment lines, the header, one row per light with 17 significant
/// digits so that a read gives back the same doubles.
std::string format_lights_csv(const LightsFile& file);

/// Writes format_lights_csv atomically.
void write_lights_csv(const std::string& path, const LightsFile& file);

/// Parses a lights file. Throws InputError naming the file, the line and what was
/// expected: a wrong header, a missing or extra column, a number that does not parse
/// or is not finite, a direction that is not unit length (±1e-6), a negative excitance,
/// an unknown kind, a duplicate id. CRLF line ends are accepted.
LightsFile parse_lights_csv(const std::string& text, const std::string& file_name);

/// Reads and parses a lights file (InputError if it cannot be opened).
LightsFile read_lights_csv(const std::string& path);

}  // namespace skyleaf
