# Warnings applied to every thicket target (not to third-party code).
add_library(thicket_warnings INTERFACE)
target_compile_options(thicket_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough
  # C++20 designated initializers leave unnamed members at their defaults on purpose.
  -Wno-missing-field-initializers)
if(THICKET_WARNINGS_AS_ERRORS)
  target_compile_options(thicket_warnings INTERFACE -Werror)
endif()
