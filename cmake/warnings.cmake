# One warning policy for every target of the project (not for third-party code).
add_library(orbit_warnings INTERFACE)
target_compile_options(orbit_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wimplicit-fallthrough)
