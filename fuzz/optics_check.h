#pragma once
// Invariants of an accepted optics file: the harness aborts on a violation,
// tests/mesh/fuzz_regressions_test.cpp expects none.
#include "skyleaf/core/name_pattern.h"
#include "skyleaf/scatter/optics_file.h"

#include <cmath>
#include <string>

namespace skyleaf::fuzz {

inline std::string side_inconsistency(const SideOptics& s) {
  const double rho = s.reflectance, tau = s.transmittance;
  if (!(std::isfinite(rho) && std::isfinite(tau) && rho >= 0.0 && tau >= 0.0 && rho + tau <= 1.0))
    return "accepted reflectance " + std::to_string(rho) + " and transmittance " + std::to_string(tau);
  return "";
}

/// The first inconsistency of an accepted optics file, "" if none.
inline std::string optics_inconsistency(const OpticsFile& f) {
  const std::size_t n = f.bands.size();
  if (n == 0) return "accepted a file without a band";
  for (const OpticsBand& b : f.bands) {
    if (!(std::isfinite(b.share) && b.share > 0.0 && b.share <= 1.0)) return "accepted a share out of (0, 1]";
    if (b.has_range() && !(b.nm_min > 0.0 && b.nm_min < b.nm_max && std::isfinite(b.nm_max))) return "accepted a bad range";
    if (b.name.empty()) return "accepted an empty band name";
  }
  if (f.ground_albedo.size() != n || f.ground_default.size() != n) return "ground not one per band";
  for (double a : f.ground_albedo)
    if (!(std::isfinite(a) && a >= 0.0 && a <= 1.0)) return "accepted a ground albedo out of [0, 1]";
  auto entry = [&](const OpticsEntry& e) -> std::string {
    if (e.bands.size() != n) return "an entry without every band";
    for (const BandSides& s : e.bands) {
      std::string broken = side_inconsistency(s.front);
      if (broken.empty()) broken = side_inconsistency(s.back);
      if (!broken.empty()) return broken;
    }
    return "";
  };
  for (const OpticsEntry& e : f.surfaces) {
    if (e.select.empty()) return "accepted a surface entry without a selector";
    if (e.select.leaves.size() > kMaxNamePatternChars) return "accepted an overlong pattern";
    const std::string broken = entry(e);
    if (!broken.empty()) return broken;
  }
  if (f.other) return entry(*f.other);
  return "";
}

}  // namespace skyleaf::fuzz
