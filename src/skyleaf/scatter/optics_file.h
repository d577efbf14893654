#pragma once
/// The optics file (`--optics FILE`, docs/optics.md) as it reads: the bands with their
/// shares, the surface entries (a selector and, per band, each face's reflectance and
/// transmittance), the entry for every other triangle, and the ground's albedo. Only
/// text: nothing here sees a mesh (optics_resolve.h matches the selectors), so the
/// readers are fuzzed on their own (fuzz/fuzz_optics.cpp).
#include "skyleaf/scatter/triangle_optics.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

struct OpticsBand {
  std::string name;               ///< letters, digits, '-' and '_'; unique in the file
  double share = 0.0;             ///< of the incoming global shortwave, (0, 1]
  double nm_min = 0.0, nm_max = 0.0;  ///< wavelengths, nm, [min, max); both 0 = not given
  bool builtin = false;           ///< one of optics_defaults.h's bands
  bool share_default = false;     ///< the share is the built-in one (not written in the file)
  std::string where;              ///< "optics.json: bands[1]" or "optics.csv:3"
  bool has_range() const { return nm_max > 0.0; }
};

/// Which triangles an entry applies to: all of the given conditions (at least one).
struct OpticsSelector {
  std::string leaves;      ///< ECMAScript regex on the whole leaf name (as --receivers); "" = any leaf
  std::string mesh;        ///< the scene mesh's name (exact); "" = any
  int64_t instance = -1;   ///< 0-based row of that mesh's instance table; −1 = any
  bool empty() const { return leaves.empty() && mesh.empty() && instance < 0; }
};

/// One band of one entry. After reading, both faces are set.
struct BandSides {
  SideOptics front, back;
  bool typical = false;  ///< the built-in typical leaf (optics_defaults.h)
  std::string where;     ///< where the band was given, for the summary and errors
};

struct OpticsEntry {
  OpticsSelector select;
  std::vector<BandSides> bands;  ///< one per OpticsFile::bands, same order
  std::string where;             ///< "optics.json: surfaces[2]" or "optics.csv:7"
};

struct OpticsFile {
  std::string path;
  std::vector<OpticsBand> bands;
  /// In file order; a triangle takes the last entry that selects it.
  std::vector<OpticsEntry> surfaces;
  /// Every triangle no surface entry selects (stems, wood, occluders); absent: absorbing
  /// (ρ = τ = 0 in every band).
  std::optional<OpticsEntry> other;
  std::vector<double> ground_albedo;  ///< per band, 0..1
  std::vector<uint8_t> ground_default;  ///< per band: 1 = the built-in soil (not in the file)
};

/// Parses optics JSON text standing for file `name` (docs/optics.md). InputError
/// "<name>: <element path>: …" (e.g. `surfaces[1].optics.par.front.reflectance`) for a
/// syntax error, an unknown key, a wrong type, and everything check_optics refuses.
OpticsFile parse_optics_json(const std::string& text, const std::string& name);

/// The same from optics CSV text (one row per band, per entry, band and face, per ground
/// band; docs/optics.md), errors "<name>:<line>[:<column>]: …".
OpticsFile parse_optics_csv(const std::string& text, const std::string& name);

/// Reads an optics file (.json or .csv, any case).
OpticsFile read_optics_file(const std::string& path);

}  // namespace skyleaf
