// libFuzzer target: the OBJ reader and everything load_mesh does after it
// (triangulation, leaves from groups or components).
#include "fuzz_check.h"
#include "mesh_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  skyleaf::fuzz::fuzz_mesh(data, size, "fuzz.obj");
  return 0;
}
