# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(phone)
add_subdirectory(cli)
add_subdirectory(gui)
add_subdirectory(tools)
