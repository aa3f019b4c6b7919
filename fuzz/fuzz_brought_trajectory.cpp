// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: a trajectory brought to `headway-cli evaluate --trajectory` (TUM or CSV), from memory.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::brought_trajectory(headway::fuzz::as_text(data, size)); });
  return 0;
}
