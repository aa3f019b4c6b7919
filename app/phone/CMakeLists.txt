# SPDX-License-Identifier: GPL-3.0-or-later
# headway_phone: the link to a phone's phyphox (one HTTP GET, the polling session) and the replay
# server that stands in for a phone, shared by headway-cli (live, serve-phone) and the window.
add_library(headway_phone STATIC
  phone_http.cpp phone_http.hpp
  live_session.cpp live_session.hpp
  phone_server.cpp phone_server.hpp
  experiment_server.cpp experiment_server.hpp
)
target_include_directories(headway_phone PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(headway_phone PUBLIC headway_core Qt6::Network PRIVATE headway_warnings)

# Headway's phyphox experiment compiled in, for ExperimentServer (the window serves it to the phone).
set(experiment_file ${PROJECT_SOURCE_DIR}/resources/phyphox/headway.phyphox)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${experiment_file})
file(READ ${experiment_file} HEADWAY_PHYPHOX_EXPERIMENT)
configure_file(phyphox_experiment.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/phyphox_experiment.cpp @ONLY)
target_sources(headway_phone PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/phyphox_experiment.cpp)
