#pragma once
// Invariants of an accepted scene description, instance table and sensor file: the harnesses abort on
// a violation, tests/mesh/fuzz_regressions_test.cpp expects none.
#include "skyleaf/scene/instance_table.h"
#include "skyleaf/scene/scene_description.h"
#include "skyleaf/scene/sensor_file.h"

#include <set>

#include <cmath>
#include <string>

namespace skyleaf::fuzz {

/// The first inconsistency of an accepted scene, "" if none.
inline std::string scene_inconsistency(const SceneDescription& s) {
  bool receiver = false;
  for (const SceneMeshEntry& e : s.meshes) {
    const SceneTransform& t = e.transform;
    if (!(std::isfinite(t.scale) && t.scale > 0.0)) return "accepted a scale that is not finite and > 0";
    if (!std::isfinite(t.rotate_z_deg)) return "accepted a non-finite rotation";
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(t.translate_m[i])) return "accepted a non-finite translation";
    if (e.path.empty()) return "accepted a mesh without a path";
    if (!(e.load.unit_to_m == 1.0 || e.load.unit_to_m == 0.01 || e.load.unit_to_m == 0.001)) return "odd unit";
    receiver |= e.role == SceneRole::kReceiver;
  }
  if (!receiver) return "accepted a scene without a receiver";
  return "";
}

/// The first inconsistency of an accepted instance table, "" if none.
inline std::string instances_inconsistency(const std::vector<SceneInstance>& rows) {
  if (rows.empty()) return "accepted a table without an instance";
  for (const SceneInstance& r : rows) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(r.offset_m[i])) return "non-finite offset at line " + std::to_string(r.line);
    if (!std::isfinite(r.rotate_z_deg)) return "non-finite rotation at line " + std::to_string(r.line);
    if (r.line < 2) return "an instance on the header's line";
  }
  return "";
}

/// The first inconsistency of an accepted sensor file, "" if none.
inline std::string sensors_inconsistency(const std::vector<SensorSpec>& sensors) {
  if (sensors.empty()) return "accepted a file without a sensor";
  std::set<std::string> names;
  std::size_t points = 0;
  for (const SensorSpec& s : sensors) {
    const std::string at = " at line " + std::to_string(s.line);
    if (s.name.empty() || !names.insert(s.name).second) return "an empty or repeated name" + at;
    if (s.line < 2) return "a sensor on the header's line";
    if (!(std::abs(glm::length(s.normal) - 1.0) < 1e-9)) return "a normal that is not unit length" + at;
    if (s.points < 1 || s.points > kMaxBarPoints) return "a point count out of range" + at;
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(s.position_m[i]) || !std::isfinite(s.end_m[i])) return "a non-finite point" + at;
    if (s.is_bar() && s.end_m == s.position_m) return "a bar of zero length" + at;
    points += static_cast<std::size_t>(s.points);
  }
  if (points > kMaxSensorPoints) return "more points than the cap";
  return "";
}

}  // namespace skyleaf::fuzz
