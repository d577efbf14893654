#pragma once
// The plant a Python Scene object holds, shared by the Scene bindings and the CARIBU
// front end (a .can scene is a Scene too).
#include <skyleaf/score/score.h>

#include <shared_mutex>
#include <string>

namespace skyleaf::python {

// One plant and its scene. Scorings share it (a shared lock each); moving its vertices
// takes it alone, so a score on another thread never sees a half-moved plant.
// `periodic`: the scene is the tile of a periodic field (--periodic, or a CARIBU
// pattern), built once: its vertices cannot be moved. `instances`: of a scene file, the
// copies that receive (--instances; empty: all).
struct PythonScene {
  PreparedPlant plant;
  bool refit = false;
  bool periodic = false;
  std::string instances;
  mutable std::shared_mutex mutex;
};

}  // namespace skyleaf::python
