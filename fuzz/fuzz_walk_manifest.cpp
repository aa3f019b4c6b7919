// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the walk-set manifest of `headway-cli evaluate` (CSV), from memory.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::walk_manifest(headway::fuzz::as_text(data, size)); });
  return 0;
}
