#pragma once
/// Virtual sensors (docs/sensors.md): points with a normal, and bars of N points
/// between two ends (a ceptometer), read from CSV. Coordinates are the scored mesh's
/// world frame (ENU metres, after the plant's --up/--unit/--north-deg or the scene's
/// transforms). Plain text parsing, no mesh: fuzzed on its own (fuzz/fuzz_sensors.cpp).
#include "skyleaf/core/math.h"

#include <cstddef>
#include <string>
#include <vector>

namespace skyleaf {

/// One row of the file: a point sensor (points == 1, end_m unused) or a bar.
struct SensorSpec {
  std::string name;
  Vec3 position_m{0.0};   ///< the point, or the bar's first end
  Vec3 normal{0, 0, 1};   ///< unit (normalised from the file's)
  Vec3 end_m{0.0};        ///< the bar's second end
  int points = 1;         ///< 1 for a point sensor, ≥ 2 for a bar (both ends included)
  std::size_t line = 0;   ///< 1-based line of the file
  bool is_bar() const { return points > 1; }
};

/// A bar holds at most this many points, a file this many in all: a typo of a few
/// digits must not ask for gigabytes of rays.
constexpr int kMaxBarPoints = 100000;
constexpr std::size_t kMaxSensorPoints = 1000000;

/// Parses sensor text standing for file `name`. Header columns: name,x,y,z,nx,ny,nz
/// required, x2,y2,z2,points optional (all four or none); a row with the four empty
/// is a point sensor, with all four a bar. InputError "<name>:<line>[:<column>]: …" for
/// an unknown, repeated or missing column, a row with a different number of cells, a
/// number that is not finite, a zero normal, a bar with points < 2 (or not an integer,
/// or above kMaxBarPoints) or coinciding ends, an empty or repeated name, or no sensor.
std::vector<SensorSpec> parse_sensor_csv(const std::string& text, const std::string& name);

/// Reads and parses the file at `path` (InputError if it cannot be opened).
std::vector<SensorSpec> read_sensor_file(const std::string& path);

/// The i-th point of a sensor (i < points): a bar's points are evenly spaced from
/// position_m (i = 0) to end_m (i = points − 1).
Vec3 sensor_point(const SensorSpec& sensor, int i);

}  // namespace skyleaf
