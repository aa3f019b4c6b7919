// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: Arbitrary bytes as a file: the format detector, then the reader it picks.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::format_detector(headway::fuzz::as_text(data, size)); });
  return 0;
}
