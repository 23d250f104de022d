// libFuzzer entry point of the "scenario" target (harness.h, README.md): an input that makes the
// loaders throw anything but io::InputError aborts, so that libFuzzer keeps it as a crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ftc::fuzz::RunScenarioInput(text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scenario: not an io::InputError: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_scenario: a non-std exception escaped the loaders\n");
    std::abort();
  }
  return 0;
}
