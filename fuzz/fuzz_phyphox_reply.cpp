// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: a phone's reply to phyphox's /get, read into chunks and written to a live recording.
#include "fuzz_live.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  headway::fuzz::phyphox_reply(headway::fuzz::as_text(data, size));
  return 0;
}
