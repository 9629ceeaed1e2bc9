// The libFuzzer entry point every fuzz target defines. The same function is
// built twice: with clang and -fsanitize=fuzzer for fuzzing (make fuzz), and
// with the normal build into a replay driver (replay_main.cpp) that ctest
// runs on every input kept in fuzz/regressions/<target>/.
//
// An entry point returns normally for any input that gig rejects the way a
// user is told (its documented exception); anything else that escapes, any
// crash or sanitizer report, is a finding.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
