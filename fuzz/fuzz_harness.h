// The fuzz harnesses (issue 8): one function per reader of outside input, fed arbitrary bytes.
// Each returns normally for any input the reader refuses with InputError (its documented error)
// or accepts; anything else — another exception, a crash, a sanitizer report, or an accepted
// result that breaks the reader's promise (an empty performance, a recording that does not read
// back) — is a finding. The libFuzzer targets (fuzz/*_fuzz.cpp) and the regression test that
// replays tests/data/fuzz_regressions/ call the same functions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "params/param_table.h"

namespace kw::fuzz {

// One harness: the bytes of one input.
using Harness = void (*)(std::string_view bytes);

void fuzz_bvh(std::string_view bytes);
void fuzz_kinect_csv(std::string_view bytes);
void fuzz_keraal(std::string_view bytes);
void fuzz_ntu(std::string_view bytes);
void fuzz_blazepose(std::string_view bytes);
void fuzz_recording(std::string_view bytes);
void fuzz_param_table(std::string_view bytes);
void fuzz_checkpoint(std::string_view bytes);
void fuzz_theta_file(std::string_view bytes);
void fuzz_client_message(std::string_view bytes);

struct Target {
  const char* name;  // as `./kw fuzz NAME` and the corpus folders name it
  Harness run;
};
// every target, in the order ./kw fuzz runs them
const std::vector<Target>& targets();

// The character and base walk the checkpoint harness restores for (with smoke_grid_settings()),
// which the checkpoint seeds (make_fuzz_seeds.cpp) are made with.
TableIdentity seed_identity();

// Stops the process (abort, which libFuzzer and the tests report) with `what` on stderr: a
// reader broke a promise without throwing.
[[noreturn]] void broken_promise(const std::string& what);

}  // namespace kw::fuzz
