# crashspeed_report: the speed identification report as PDF (QtGui, no Widgets).
add_library(crashspeed_report STATIC
  report.cpp report.h
  report_chart.cpp report_chart.h
  report_labels.cpp report_labels.h
)
target_link_libraries(crashspeed_report PUBLIC crashspeed_casefile Qt6::Gui PRIVATE crashspeed_warnings)
target_include_directories(crashspeed_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(crashspeed_report PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
