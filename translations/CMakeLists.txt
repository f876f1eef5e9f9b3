# The interface's catalogues (crashspeed_en.ts, crashspeed_zh_CN.ts), built
# into crashspeed_ui under :/i18n. lupdate (target crashspeed_ui_lupdate)
# scans every ui/ source and the core's strings, marked CS_TR(...) =
# QT_TRANSLATE_NOOP("core", ...) in core/tr.h; lupdate does not expand that
# macro, so a script lists the literals in a file that only lupdate reads
# (regenerated whenever the catalogues are updated). The report embeds the
# Chinese catalogue itself as well (ui/report/CMakeLists.txt), for the CLI.
file(GLOB CRASHSPEED_CORE_TR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
set(CRASHSPEED_CORE_STRINGS ${CMAKE_CURRENT_BINARY_DIR}/core_strings_for_lupdate.cpp)
string(REPLACE ";" "|" core_tr_sources "${CRASHSPEED_CORE_TR_SOURCES}")
add_custom_target(crashspeed_core_strings
  COMMAND ${CMAKE_COMMAND} -DSOURCES=${core_tr_sources} -DOUTPUT=${CRASHSPEED_CORE_STRINGS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/extract_core_strings.cmake
  BYPRODUCTS ${CRASHSPEED_CORE_STRINGS}
  COMMENT "Listing the core's translatable strings for lupdate"
  VERBATIM)
file(GLOB_RECURSE CRASHSPEED_TR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/ui/*.cpp ${CMAKE_SOURCE_DIR}/ui/*.h)
qt_add_translations(crashspeed_ui
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/crashspeed_en.ts
           ${CMAKE_CURRENT_SOURCE_DIR}/crashspeed_zh_CN.ts
  SOURCES ${CRASHSPEED_TR_SOURCES} ${CRASHSPEED_CORE_STRINGS}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
add_dependencies(crashspeed_ui_lupdate crashspeed_core_strings)
