// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: The project file (.headway, JSON), written back and read again.
#include "fuzz_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::project(headway::fuzz::as_text(data, size)); });
  return 0;
}
