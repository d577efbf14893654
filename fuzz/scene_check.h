#pragma once
// Invariants of an accepted scene description and instance table: the harnesses abort on
// a violation, tests/mesh/fuzz_regressions_test.cpp expects none.
#include "skyleaf/scene/instance_table.h"
#include "skyleaf/scene/scene_description.h"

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

}  // namespace skyleaf::fuzz
