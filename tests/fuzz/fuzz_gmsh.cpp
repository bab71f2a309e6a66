// libFuzzer target: the Gmsh .msh 4.1 reader (io/gmsh_reader.hpp) on arbitrary text, read as a
// 2D and as a 3D mesh. Malformed files must end in an InputError naming file and line; any
// other exception, a crash, a sanitizer report or a leak is a bug and stops the fuzzer.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "io/gmsh_reader.hpp"

namespace {
template <int D>
void read(const std::string& text) {
  try {
    (void)bastion::parse_gmsh<D>(text, "fuzz.msh");
  } catch (const bastion::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_gmsh: exception that is not an InputError: %s\n", e.what());
    std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  read<2>(text);
  read<3>(text);
  return 0;
}
