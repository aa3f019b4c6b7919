# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package, made by CPack from the install rules (scripts/package -> out/headway_VERSION_amd64.deb).
# Its dependencies are the Debian packages of the libraries the programs link, found by dpkg-shlibdeps.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "headway")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "Headway developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "pedestrian dead reckoning studio with Kalman-filter heading")
set(CPACK_PACKAGE_DESCRIPTION
    "Headway estimates a walk from a phone's inertial sensors (steps, step lengths and\n"
    "headings) and corrects the compass heading with the corridors of the building:\n"
    "OHD, GHD, LHD, the Kalman-filter heading compensation KHD and its robust\n"
    "variant RKHD. The desktop application draws the walk on the plan and explains\n"
    "every step, with guided lessons for teaching. The command line, headway-cli,\n"
    "runs the same analyses, simulations and figure exports.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)  # Debian ships stripped programs; the debug info stays in build/release
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # headway_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(HEADWAY_PACKAGE_MAINTAINER "Headway developers <headway@users.noreply.invalid>" CACHE STRING
    "The Maintainer field of the Debian package")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${HEADWAY_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Drawing needs a font; scripts/setup installs the same one for the build.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE "xz")
include(CPack)
