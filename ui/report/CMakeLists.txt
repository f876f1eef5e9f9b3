# crashspeed_report: the speed identification report as PDF and .odt (QtGui,
# no Widgets), its formulas typeset by crashspeed_typeset.
add_library(crashspeed_report STATIC
  report.cpp report.h
  report_builder.cpp report_builder.h
  report_sections.cpp
  report_calculation.cpp
  report_chain.cpp
  report_uncertainty.cpp
  report_symbol.cpp report_symbol.h
  report_checks.cpp report_checks.h
  report_formula.cpp report_formula.h
  report_odt.cpp
  report_opinion.cpp report_opinion.h
  report_pages.cpp report_pages.h
  report_progress.h
  report_text.cpp report_text.h
  report_chart.cpp report_chart.h
  report_labels.cpp report_labels.h
  report_images.cpp report_images.h
  report_language.cpp report_language.h
)
target_link_libraries(crashspeed_report PUBLIC crashspeed_casefile Qt6::Gui PRIVATE crashspeed_typeset crashspeed_warnings)
target_include_directories(crashspeed_report PUBLIC ${CMAKE_SOURCE_DIR}/ui)
target_compile_definitions(crashspeed_report PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)

# A Chinese report prints the core's texts in Chinese in any process (the CLI
# does not link crashspeed_ui, which embeds the interface catalogues): the
# report embeds the Chinese catalogue itself, under :/report/i18n
# (report_language.h). Without Qt's LinguistTools the core's texts stay English.
find_package(Qt6 QUIET COMPONENTS LinguistTools)
if(COMMAND qt_add_lrelease)
  qt_add_lrelease(crashspeed_report
    TS_FILES ${CMAKE_SOURCE_DIR}/translations/crashspeed_zh_CN.ts
    QM_FILES_OUTPUT_VARIABLE crashspeed_report_qm)
  qt_add_resources(crashspeed_report crashspeed_report_i18n
    PREFIX /report/i18n
    BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${crashspeed_report_qm})
endif()
