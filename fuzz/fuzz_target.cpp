// One libFuzzer target: KW_FUZZ_HARNESS (set per executable in fuzz/CMakeLists.txt) names the
// harness of fuzz_harness.h it feeds.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  KW_FUZZ_HARNESS(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
