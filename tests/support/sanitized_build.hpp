// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Whether this test binary runs under the sanitizers (scripts/test --sanitize builds with ASan +
// UBSan): there the code runs five to ten times slower and varies with the machine's load, so
// tests measure and report their timings but check their budgets only in the release suite.

namespace headway::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace headway::test
