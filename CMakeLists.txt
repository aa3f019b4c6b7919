# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(Headway VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Pedestrian dead reckoning studio: Kalman-filter heading compensation (KHD)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" "/usr/share/cmake/geographiclib")

option(HEADWAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEADWAY_BUILD_TESTS "Build the tests" ON)
option(HEADWAY_BUILD_BENCH "Build the benchmarks" ON)
option(HEADWAY_BUILD_FUZZ "Build only core and the libFuzzer targets in fuzz/ (clang; no Qt, tests or GUI)" OFF)

include(HeadwayWarnings)
include(HeadwayVersion)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(Boost 1.71 REQUIRED)  # header-only: Boost.Geometry's R-tree (map matching)
find_package(PNG REQUIRED)  # libpng: floor images and walls masks read row by row (plan/png_rows)
find_package(PkgConfig REQUIRED)
pkg_check_modules(QRENCODE REQUIRED IMPORTED_TARGET libqrencode)  # the phyphox experiment's QR code

if(HEADWAY_BUILD_FUZZ)
  # scripts/fuzz: core instrumented for libFuzzer, one executable per parser; nothing else.
  add_subdirectory(core)
  add_subdirectory(fuzz)
  return()
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Test Concurrent Network)
find_package(QCustomPlotQt6 REQUIRED)

# Where the shared real recordings live: ../shared/data beside the checkout.
set(HEADWAY_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the shared third-party recordings used by the real-data tests")

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
include(HeadwayInstall)
include(HeadwayPackage)

if(HEADWAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(HEADWAY_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
