#pragma once
/// @file fuzz_input.hpp
/// @brief What every fuzz target shares: a scratch folder of the process's own where the input
/// becomes a file (the readers take paths, as users give them), and the one rule a target checks:
/// bad input may only raise InputError; anything else (another exception, a crash, a sanitizer
/// report, a hang, an allocation past the limit) is a defect.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/base/error.hpp"

namespace bitsim::fuzz {

/// A folder made for this process under $TMPDIR (or /tmp), removed at exit.
const std::string& scratch_folder();

/// Writes `size` bytes to scratch_folder()/`name` and gives its path.
std::string write_scratch_file(const std::string& name, const std::uint8_t* data, std::size_t size);

/// Runs `read`: returning or raising InputError is the right answer to any input; any other
/// exception is reported and aborts, which the fuzzer records as a crash.
template <class Read>
void expect_clean(Read&& read) {
  try {
    read();
  } catch (const core::InputError&) {
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz: not an InputError: %s\n", error.what());
    std::abort();
  }
}

}  // namespace bitsim::fuzz
