// libFuzzer target: a scenario through `bastion check`'s path (app/run_command.cpp check_dim):
// parse the TOML, build the model, initialise it (zero cycles). Bad input must end in an
// InputError (file, line, key) and an invalid initial state in a NumericalError; anything else
// (another exception, a crash, a sanitizer report, a leak) is a bug and stops the fuzzer.
// Built in the sanitizer build (clang, BASTION_SANITIZE); `make fuzz` runs it (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/size_limit.hpp"
#include "io/toml_params.hpp"
#include "model/build.hpp"

namespace {
template <int D>
void check(const bastion::Params& root) {
  bastion::Model<D> model = bastion::build_model<D>(root);
  model.sim->initialize();
}
}  // namespace

// Models of at most 20 000 points (a lattice, a mesh): the examples at their spacings are larger,
// and the fuzzer reaches them through mutated spacings; 10^6 executions stay within hours.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  bastion::set_model_size_limit(20000);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bastion::Params root = bastion::parse_toml_params(text, "fuzz.toml");
    switch (bastion::read_header(root).dimension) {
      case 1: check<1>(root); break;
      case 2: check<2>(root); break;
      default: check<3>(root); break;
    }
  } catch (const bastion::InputError&) {
  } catch (const bastion::NumericalError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scenario: exception that is not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
