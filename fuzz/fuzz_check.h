#pragma once
// What every harness asserts, beyond "no crash, no sanitizer report": a rejected input
// is an InputError whose message names the file; an accepted one is internally
// consistent. A violation aborts, which libFuzzer records as a crash with its input.
#include "mesh_check.h"
#include "skyleaf/core/error.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace skyleaf::fuzz {

[[noreturn]] inline void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant violated: %s: %s\n", what, detail.c_str());
  std::abort();
}

/// Runs `parse` on an input standing for file `name`. InputError: its message must be
/// non-empty and name the file. Any other exception is a bug (it would reach the user
/// as exit code 1 "internal" rather than a clear bad-input message).
template <typename Parse>
void expect_clean(const std::string& name, Parse&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.empty()) violated("InputError without a message", name);
    if (what.find(name) == std::string::npos) violated("InputError message does not name the file", what);
  } catch (const std::exception& e) {
    violated("exception other than InputError", e.what());
  }
}

/// Loads `data` as mesh file `name` (its extension picks the reader) and checks it.
inline void fuzz_mesh(const uint8_t* data, std::size_t size, const std::string& name) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  expect_clean(name, [&] {
    MeshLoadReport report;
    const Mesh mesh = load_mesh_from_bytes(bytes, name, MeshLoadOptions{}, &report);
    const std::string broken = mesh_inconsistency(mesh, report);
    if (!broken.empty()) violated("mesh", broken);
  });
}

}  // namespace skyleaf::fuzz
