// skyleaf._skyleaf: the library's entry points for the Python package (python/skyleaf).
// The library's errors become Python's: InputError (bad input) a ValueError with the
// same message, IoError an OSError; a failed invariant (a bug) a RuntimeError.
#include "bindings.h"

#include <skyleaf/core/error.h>
#include <skyleaf/core/version.h>

namespace nb = nanobind;

NB_MODULE(_skyleaf, m) {
  m.doc() = "skyleaf's C++ library (private: use the skyleaf package)";
  m.attr("__version__") = skyleaf::skyleaf_version();
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const skyleaf::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const skyleaf::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  skyleaf::python::bind_sky(m);
  skyleaf::python::bind_plant(m);
  skyleaf::python::bind_caribu(m);
  skyleaf::python::bind_weather(m);
}
