#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Test: every source file of the repository (C++, CMake, shell) names its licence in an SPDX line
# within its first three lines, and LICENSE holds the GPL's text.
# Usage: check_spdx.sh SOURCE_DIR
set -euo pipefail
cd "$1"
grep -q "GNU GENERAL PUBLIC LICENSE" LICENSE && grep -q "Version 3, 29 June 2007" LICENSE ||
  { echo "error: LICENSE does not hold the GNU GPL version 3" >&2; exit 1; }
missing=0
while IFS= read -r f; do
  if ! head -n 3 "$f" | grep -q "SPDX-License-Identifier: GPL-3.0-or-later"; then
    echo "error: $f: no 'SPDX-License-Identifier: GPL-3.0-or-later' line in its first three lines" >&2
    missing=$((missing + 1))
  fi
done < <(find core widgets app tests bench fuzz scripts cmake .ci -type f \
           \( -name '*.cpp' -o -name '*.hpp' -o -name '*.sh' -o -name 'CMakeLists.txt' -o -name '*.cmake' \
              -o -path 'scripts/*' -o -path '.ci/*' \) ! -path 'tests/data/*' ! -path '*/corpus/*' | sort;
         echo CMakeLists.txt)
[[ $missing -eq 0 ]] && echo "every source file has its SPDX line"
exit $((missing > 0))
