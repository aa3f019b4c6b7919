// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every fuzz target's body (fuzz/fuzz_*.cpp call one each; the regression test replays findings
// through them).
#include "fuzz_images.hpp"
#include "fuzz_json.hpp"
#include "fuzz_live.hpp"
#include "fuzz_readers.hpp"
