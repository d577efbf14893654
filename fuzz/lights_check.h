#pragma once
// Invariants of a successfully parsed lights file: the harness aborts on a violation,
// tests/mesh/fuzz_regressions_test.cpp expects none.
#include "skyleaf/sky/lights_io.h"

#include <cmath>
#include <set>
#include <string>

namespace skyleaf::fuzz {

/// The first invariant `file` breaks, or "" when none. `name` is passed to the reparse.
inline std::string lights_inconsistency(const LightsFile& file, const std::string& name) {
  std::set<int> ids;
  for (const Light& l : file.lights) {
    if (!std::isfinite(l.excitance) || l.excitance < 0.0) return "excitance not finite and >= 0";
    if (!std::isfinite(l.solid_angle_sr) || l.solid_angle_sr < 0.0) return "solid angle not finite and >= 0";
    if (!(std::abs(glm::length(l.direction) - 1.0) < 1e-12)) return "direction not unit";
    if (!ids.insert(l.id).second) return "duplicate id";
  }
  // What was read writes back and reads again to the same lights.
  const LightsFile again = parse_lights_csv(format_lights_csv(file), name);
  if (again.lights.size() != file.lights.size() || again.relative != file.relative) return "round trip changed the file";
  for (std::size_t i = 0; i < file.lights.size(); ++i)
    if (again.lights[i].id != file.lights[i].id || again.lights[i].kind != file.lights[i].kind ||
        again.lights[i].excitance != file.lights[i].excitance ||
        again.lights[i].solid_angle_sr != file.lights[i].solid_angle_sr)
      return "round trip is not exact";
  return "";
}

}  // namespace skyleaf::fuzz
