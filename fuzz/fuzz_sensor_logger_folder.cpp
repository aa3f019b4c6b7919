// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: A Sensor Logger export folder (the input cut at form feeds into its files).
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::expect_only_input_errors([&] { headway::fuzz::sensor_logger_folder(headway::fuzz::as_text(data, size)); });
  return 0;
}
