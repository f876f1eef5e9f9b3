# One interface target carries the project's warning set; the presets decide
# whether warnings are errors (CMAKE_COMPILE_WARNING_AS_ERROR).
add_library(crashspeed_warnings INTERFACE)
target_compile_options(crashspeed_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
     -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
     -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough -Wno-missing-field-initializers>)
