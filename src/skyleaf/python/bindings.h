#pragma once
// The parts of the extension module skyleaf._skyleaf, each defined in its own file.
#include <nanobind/nanobind.h>

namespace skyleaf::python {

void bind_sky(nanobind::module_& m);    // sky_bindings.cpp
void bind_plant(nanobind::module_& m);  // plant_bindings.cpp
void bind_caribu(nanobind::module_& m);  // caribu_bindings.cpp
void bind_weather(nanobind::module_& m);  // weather_bindings.cpp

}  // namespace skyleaf::python
