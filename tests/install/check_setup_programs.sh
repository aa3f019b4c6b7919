#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Test: every program the tests and the package step call is installed by scripts/setup, or comes
# with every Debian system (an Essential package, or one of priority required, which debootstrap
# installs). A program present only on a developer's machine (as
# `file` was, which CPack's dpkg-shlibdeps step runs) fails here instead of on a fresh machine.
# Usage: check_setup_programs.sh SOURCE_DIR
set -euo pipefail
src=$1
# The programs run by ctest's tests and fixtures: CPack and the Debian tools behind it
# (dpkg-shlibdeps runs file and objdump; CPack strips with strip), the package tests' dpkg and
# dpkg-deb, the read-only folder's mount, and the shell tools of the fixtures.
programs=(cpack ctest cmake ninja dpkg dpkg-deb dpkg-shlibdeps file objdump strip gzip mount umount bash env)
mapfile -t listed < <("$src/scripts/setup" --list)
failed=0
owner() {  # the package that installed a program, tried at its path and at the usr-merged twins
  local path=$1 name
  name=$(basename "$path")
  for p in "$path" "$(readlink -f "$path")" "/usr/bin/$name" "/bin/$name" "/usr/sbin/$name" "/sbin/$name"; do
    local pkg
    pkg=$(dpkg -S "$p" 2>/dev/null | head -n1 | cut -d: -f1) || true
    if [[ -n "$pkg" ]]; then echo "$pkg"; return; fi
  done
}
for prog in "${programs[@]}"; do
  path=$(command -v "$prog" || true)
  if [[ -z "$path" ]]; then
    echo "error: '$prog' is not installed: add its package to scripts/setup" >&2
    failed=1
    continue
  fi
  pkg=$(owner "$path")
  if [[ -z "$pkg" ]]; then
    echo "error: '$prog' ($path) belongs to no Debian package: scripts/setup cannot install it" >&2
    failed=1
    continue
  fi
  base=$(dpkg-query -W -f='${Essential} ${Priority}' "$pkg" 2>/dev/null || true)
  if printf '%s\n' "${listed[@]}" | grep -qx "$pkg"; then
    echo "$prog: $pkg (scripts/setup)"
  elif [[ "$base" == yes* || "$base" == *required ]]; then
    echo "$prog: $pkg (every Debian system)"
  else
    echo "error: '$prog' comes from the package '$pkg', which scripts/setup does not install" >&2
    failed=1
  fi
done
exit $failed
