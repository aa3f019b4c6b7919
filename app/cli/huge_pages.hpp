// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// headway-cli asks glibc to back its large arrays with transparent huge pages.

namespace headway::cli {

/// With glibc, where the kernel gives transparent huge pages on request (`madvise` mode, Debian's
/// default) and GLIBC_TUNABLES does not already say: sets `glibc.malloc.hugetlb=1` and re-executes
/// the program, so that malloc marks its heap MADV_HUGEPAGE. An analysis first-touches tens of MB
/// of new arrays (the streams, the IMU grid, the attitude); with 2 MB pages instead of 4 KB ones
/// that is hundreds of page faults instead of tens of thousands. Measured on the one-hour log:
/// docs/speed.md. HEADWAY_HUGE_PAGES=0 turns it off. Returns (doing nothing) when it does not
/// apply or the re-execution fails; the tunable can only be set before the program starts.
void use_huge_pages(char** argv);

}  // namespace headway::cli
