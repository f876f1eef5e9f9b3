# crashspeed_ui: widgets, panels, charts and view-models (static library).
# The non-widget logic (number parsing and formatting, the form view-model,
# chart-series builders, core-text translation) lives here too, so that the
# tests link it and check it without pixels.
set(CRASHSPEED_UI_SOURCES
  action_icons.cpp action_icons.h
  annex_format.cpp annex_format.h
  annex_panel.cpp annex_panel.h
  annex_picker.cpp annex_picker.h
  annex_table_view.cpp annex_table_view.h
  about.cpp about.h
  app_setup.cpp app_setup.h
  band_bar.cpp band_bar.h
  cached_label.cpp cached_label.h first_frame.h
  basis_dialog.cpp basis_dialog.h
  case_bridge.cpp case_bridge.h
  case_document.cpp case_document.h
  case_file_guard.cpp case_file_guard.h
  case_file_controller.cpp case_file_controller.h
  case_info_dialog.cpp case_info_dialog.h
  case_view.cpp case_view.h
  core_text.cpp core_text.h
  errata_demo.cpp errata_demo.h
  errata_view.cpp errata_view.h
  form_model.cpp form_model.h
  form_panel.cpp form_panel.h
  input_row.cpp input_row.h
  language.cpp language.h
  main_window.cpp main_window.h
  message_view.cpp message_view.h
  navigator.cpp navigator.h
  number_format.cpp number_format.h
  number_parse.cpp number_parse.h
  panel_title.cpp panel_title.h
  result_view.cpp result_view.h
  results_text.cpp results_text.h
  screenshot.cpp screenshot.h
  solutions_view.cpp solutions_view.h
  teaching_entries.cpp teaching_entries.h
  uncertainty_case.cpp uncertainty_case.h
  uncertainty_inputs.cpp uncertainty_inputs.h
  uncertainty_model.cpp uncertainty_model.h
  uncertainty_runner.cpp uncertainty_runner.h
  uncertainty_view.cpp uncertainty_view.h
  verification_view.cpp verification_view.h
  zoom.cpp zoom.h
  charts/chart_canvas.cpp charts/chart_canvas.h
  charts/chart_series.cpp charts/chart_series.h
  charts/chart_tabs.cpp charts/chart_tabs.h
  charts/factor_chart.cpp charts/factor_chart.h
  charts/sweep_chart.cpp charts/sweep_chart.h
  charts/trajectory_chart.cpp charts/trajectory_chart.h
  charts/cdf_chart.cpp charts/cdf_chart.h
  charts/histogram_chart.cpp charts/histogram_chart.h
  charts/tornado_chart.cpp charts/tornado_chart.h
  charts/verification_chart.cpp charts/verification_chart.h
)
add_library(crashspeed_ui STATIC ${CRASHSPEED_UI_SOURCES})
add_dependencies(crashspeed_ui crashspeed_git_version)
target_include_directories(crashspeed_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                         PRIVATE ${CRASHSPEED_GENERATED_DIR})
target_link_libraries(crashspeed_ui PUBLIC crashspeed_core crashspeed_casefile crashspeed_report
                                           Qt6::Widgets Qt6::Charts Qt6::PrintSupport
                                    PRIVATE crashspeed_warnings)
target_compile_definitions(crashspeed_ui PRIVATE QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING)

qt_add_resources(crashspeed_ui crashspeed_resources
  PREFIX /
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES ${CMAKE_SOURCE_DIR}/resources/icons/hicolor/32x32/crashspeed.png
        ${CMAKE_SOURCE_DIR}/resources/icons/hicolor/64x64/crashspeed.png
        ${CMAKE_SOURCE_DIR}/resources/icons/hicolor/256x256/crashspeed.png)

# The translation catalogues. lupdate scans the ui sources and the core's
# strings, marked CS_TR(...) = QT_TRANSLATE_NOOP("core", ...) in core/tr.h;
# lupdate does not expand that macro, so a script lists the literals in a
# file that only lupdate reads (regenerated whenever update_translations runs).
file(GLOB CRASHSPEED_CORE_TR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
set(CRASHSPEED_CORE_STRINGS ${CMAKE_CURRENT_BINARY_DIR}/core_strings_for_lupdate.cpp)
string(REPLACE ";" "|" core_tr_sources "${CRASHSPEED_CORE_TR_SOURCES}")
add_custom_target(crashspeed_core_strings
  COMMAND ${CMAKE_COMMAND} -DSOURCES=${core_tr_sources} -DOUTPUT=${CRASHSPEED_CORE_STRINGS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/extract_core_strings.cmake
  BYPRODUCTS ${CRASHSPEED_CORE_STRINGS}
  COMMENT "Listing the core's translatable strings for lupdate"
  VERBATIM)
list(TRANSFORM CRASHSPEED_UI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# The case-file and report libraries' tr() texts (context "casefile").
file(GLOB CRASHSPEED_CASEFILE_TR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/casefile/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
qt_add_translations(crashspeed_ui
  TS_FILES ${CMAKE_SOURCE_DIR}/translations/crashspeed_en.ts
           ${CMAKE_SOURCE_DIR}/translations/crashspeed_zh_CN.ts
  SOURCES ${CRASHSPEED_UI_SOURCES} ${CRASHSPEED_CASEFILE_TR_SOURCES} ${CRASHSPEED_CORE_STRINGS}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
add_dependencies(crashspeed_ui_lupdate crashspeed_core_strings)
