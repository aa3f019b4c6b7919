// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: Headway's plain CSV recording (t_s, acc_x, ...), from memory.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::headway_csv(headway::fuzz::as_text(data, size)); });
  return 0;
}
