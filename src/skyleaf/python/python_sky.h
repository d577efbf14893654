#pragma once
// The sky a Python Sky object holds: the lights a scoring uses, and the computed Sky
// when it was made here (a sky read from a directory has only its lights and summary).
#include <skyleaf/sky/sky.h>
#include <skyleaf/sky/sky_source.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skyleaf::python {

struct PythonSky {
  SkySource source;
  std::optional<Sky> sky;
  /// A cumulative weather sky: the files `skyleaf sky --weather -o DIR` writes (name,
  /// text), which Sky.write() writes again.
  std::vector<std::pair<std::string, std::string>> files;
};

}  // namespace skyleaf::python
