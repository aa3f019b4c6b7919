# Warnings and sanitizers shared by every Headway target.
add_library(headway_warnings INTERFACE)
target_compile_options(headway_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(HEADWAY_SANITIZE)
  target_compile_options(headway_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(headway_warnings INTERFACE -fsanitize=address,undefined)
endif()
