#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Test fixture: the Debian package made by CPack from the already built tree (no second build), then
# unpacked with dpkg -x into DEST/root, where the package tests run the installed programs.
# Usage: make_package_root.sh CPACK BUILD_DIR DEST
set -euo pipefail
cpack=$1 build=$2 dest=$3
rm -rf "$dest"
mkdir -p "$dest"
start=$(date +%s)
# gzip rather than the package's xz: the same files, packed in a few seconds on a busy machine.
if ! "$cpack" --config "$build/CPackConfig.cmake" -B "$dest" -D CPACK_DEBIAN_COMPRESSION_TYPE=gzip > "$dest/cpack.log" 2>&1; then
  cat "$dest/cpack.log"
  echo "make_package_root: error: cpack failed" >&2
  exit 1
fi
debs=("$dest"/*.deb)
[[ -f ${debs[0]} ]] || { echo "make_package_root: error: cpack made no .deb in $dest" >&2; exit 1; }
dpkg -x "${debs[0]}" "$dest/root"
echo "packaged and unpacked $(basename "${debs[0]}") ($(du -k "${debs[0]}" | cut -f1) KiB) in $(( $(date +%s) - start )) s"
