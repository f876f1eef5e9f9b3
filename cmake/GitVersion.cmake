# Generates git_version.h at build time (not only at configure time), so that
# --version and About always name the commit the binary was built from.
set(CRASHSPEED_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${CRASHSPEED_GENERATED_DIR})
add_custom_target(crashspeed_git_version
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CRASHSPEED_GENERATED_DIR}/git_version.h
          -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteGitVersion.cmake
  BYPRODUCTS ${CRASHSPEED_GENERATED_DIR}/git_version.h
  COMMENT "Recording the git commit"
  VERBATIM)
