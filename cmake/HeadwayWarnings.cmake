# SPDX-License-Identifier: GPL-3.0-or-later
# Warnings and sanitizers shared by every Headway target.
add_library(headway_warnings INTERFACE)
target_compile_options(headway_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(HEADWAY_SANITIZE)
  target_compile_options(headway_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(headway_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(HEADWAY_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEADWAY_BUILD_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for the fuzzer in every Headway object; the targets link libFuzzer.
  target_compile_options(headway_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(headway_warnings INTERFACE -fsanitize=address,undefined)
endif()
