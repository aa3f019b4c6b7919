# SPDX-License-Identifier: GPL-3.0-or-later
# The GUI tests' home folders, emptied and made again before a ctest run (tests/CMakeLists.txt):
#   cmake -DROOT=<folder of the homes> "-DHOMES=<home;home;...>" -P FreshTestHomes.cmake
# Each home must exist when its test starts (and its path be short): fontconfig, given a HOME that is
# not there or a long one, leaks what it allocated for it (LeakSanitizer fails the sanitizer run on it).
file(REMOVE_RECURSE "${ROOT}")
foreach(home IN LISTS HOMES)
  file(MAKE_DIRECTORY "${home}/.config" "${home}/.local/share" "${home}/.cache")
endforeach()
