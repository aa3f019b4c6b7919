# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules: `cmake --install build/release --prefix P` lays Headway out as a desktop application.
#   P/bin/headway, P/bin/headway-cli
#   P/share/headway/          the sample projects and the lessons (the layout of sample_data/, so the
#                             lessons' ../../<walk> paths hold; the programs look here first, relative
#                             to their own folder: bin/../share/headway)
#   P/share/applications/headway.desktop, P/share/mime/packages/headway.xml (.headway projects)
#   P/share/icons/hicolor/{scalable,NxN}/apps/headway.{svg,png}
#   P/share/man/man1/headway.1.gz, headway-cli.1.gz (docs/man, generated from --help: scripts/make-man-pages)
#   P/share/bash-completion/completions/headway-cli
#   P/share/doc/headway/      copyright and changelog
include(GNUInstallDirs)
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

install(TARGETS headway headway-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY "${PROJECT_SOURCE_DIR}/sample_data/" DESTINATION ${CMAKE_INSTALL_DATADIR}/headway
        FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)

install(FILES "${PROJECT_SOURCE_DIR}/resources/headway.desktop" DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES "${PROJECT_SOURCE_DIR}/resources/headway-mime.xml" DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME headway.xml)
install(FILES "${PROJECT_SOURCE_DIR}/resources/headway.svg"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size IN LISTS HEADWAY_ICON_SIZES)
  install(FILES "${HEADWAY_ICON_DIR}/${size}x${size}/headway.png"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES "${PROJECT_SOURCE_DIR}/resources/headway-cli.bash-completion"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME headway-cli)

# Man pages, compressed as Debian's policy asks (gzip -n: no time stamp, the same bytes each build).
set(man_dir "${PROJECT_BINARY_DIR}/man")
set(man_outputs "")
foreach(page headway headway-cli)
  add_custom_command(
    OUTPUT "${man_dir}/${page}.1.gz"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${man_dir}"
    COMMAND sh -c "gzip -9 -n -c '${PROJECT_SOURCE_DIR}/docs/man/${page}.1' > '${man_dir}/${page}.1.gz'"
    DEPENDS "${PROJECT_SOURCE_DIR}/docs/man/${page}.1"
    VERBATIM)
  list(APPEND man_outputs "${man_dir}/${page}.1.gz")
endforeach()
add_custom_target(headway_man_pages ALL DEPENDS ${man_outputs})
install(FILES ${man_outputs} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# Debian wants the changelog compressed too.
add_custom_command(
  OUTPUT "${PROJECT_BINARY_DIR}/doc/changelog.gz"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/doc"
  COMMAND sh -c "gzip -9 -n -c '${PROJECT_SOURCE_DIR}/resources/debian/changelog' > '${PROJECT_BINARY_DIR}/doc/changelog.gz'"
  DEPENDS "${PROJECT_SOURCE_DIR}/resources/debian/changelog"
  VERBATIM)
add_custom_target(headway_doc_files ALL DEPENDS "${PROJECT_BINARY_DIR}/doc/changelog.gz")
install(FILES "${PROJECT_SOURCE_DIR}/resources/debian/copyright" "${PROJECT_BINARY_DIR}/doc/changelog.gz"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/headway)
