# SPDX-License-Identifier: GPL-3.0-or-later
# Build tools: not installed, they make files that are.
add_executable(headway-render-icon render_icon.cpp)
target_link_libraries(headway-render-icon PRIVATE Qt6::Gui Qt6::Svg headway_warnings)

# The icon's PNG sizes for the hicolor theme, from resources/headway.svg.
set(HEADWAY_ICON_SIZES 16 22 24 32 48 64 128 256 CACHE INTERNAL "PNG sizes of the installed icon")
set(HEADWAY_ICON_DIR "${PROJECT_BINARY_DIR}/icons" CACHE INTERNAL "where the icon's PNG sizes are rendered")
set(icon_outputs "")
foreach(size IN LISTS HEADWAY_ICON_SIZES)
  list(APPEND icon_outputs "${HEADWAY_ICON_DIR}/${size}x${size}/headway.png")
endforeach()
add_custom_command(
  OUTPUT ${icon_outputs}
  COMMAND headway-render-icon "${PROJECT_SOURCE_DIR}/resources/headway.svg" "${HEADWAY_ICON_DIR}" ${HEADWAY_ICON_SIZES}
  DEPENDS headway-render-icon "${PROJECT_SOURCE_DIR}/resources/headway.svg"
  COMMENT "Rendering the icon's PNG sizes"
  VERBATIM)
add_custom_target(headway_icons ALL DEPENDS ${icon_outputs})
