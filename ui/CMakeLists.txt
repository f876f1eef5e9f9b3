# The interface above the core, one library per layer (docs/architecture.md):
#   casefile/  crashspeed_casefile  QtCore   the case and its file format (also for the CLI)
#   report/    crashspeed_report    QtGui    the speed identification report (also for the CLI)
#   models/    crashspeed_models    QtGui    view-models without widgets: the form and
#              uncertainty models, the case document and its undo commands, number
#              parsing and formatting, core texts
#   typeset/   crashspeed_typeset   QtGui    formulas typeset from LaTeX (ui/typeset/CMakeLists.txt)
#   the rest   crashspeed_ui        Widgets  the window shell, the form panel, the uncertainty,
#              case, Annex B and teaching views, charts, common widgets
# Every include is written from ui/ ("models/form_model.h"); core headers by name.

# crashspeed_models must not use Qt Widgets: it links Qt Gui only, so a widget
# header included there does not compile.
add_library(crashspeed_models STATIC
  models/annex_format.cpp models/annex_format.h
  models/case_bridge.cpp models/case_bridge.h
  models/case_commands.cpp models/case_commands.h
  models/case_document.cpp models/case_document.h models/case_document_links.cpp
  models/case_file_guard.cpp models/case_file_guard.h
  models/case_links.cpp models/case_links.h
  models/core_text.cpp models/core_text.h
  models/form_model.cpp models/form_model.h
  models/message_texts.cpp models/message_texts.h
  models/number_format.cpp models/number_format.h
  models/number_parse.cpp models/number_parse.h
  models/results_text.cpp models/results_text.h
  models/uncertainty_case.cpp models/uncertainty_case.h
  models/uncertainty_model.cpp models/uncertainty_model.h
  models/uncertainty_runner.cpp models/uncertainty_runner.h
)
target_include_directories(crashspeed_models PUBLIC ${CMAKE_SOURCE_DIR}/ui)
target_link_libraries(crashspeed_models PUBLIC crashspeed_core crashspeed_casefile Qt6::Gui PRIVATE crashspeed_warnings)
target_compile_definitions(crashspeed_models PRIVATE QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING)

set(CRASHSPEED_UI_SOURCES
  shell/about.cpp shell/about.h
  shell/app_setup.cpp shell/app_setup.h
  shell/case_file_controller.cpp shell/case_file_controller.h
  shell/first_frame.h
  shell/language.cpp shell/language.h
  shell/main_window.cpp shell/main_window.h shell/main_window_menus.cpp
  shell/navigator.cpp shell/navigator.h
  shell/screenshot.cpp shell/screenshot.h
  shell/zoom.cpp shell/zoom.h
  help/action_text.cpp help/action_text.h
  help/help_browser.cpp help/help_browser.h
  help/help_pages.cpp help/help_pages.h
  help/help_window.cpp help/help_window.h
  panel/basis_dialog.cpp panel/basis_dialog.h
  panel/chart_tabs.cpp panel/chart_tabs.h
  panel/derivation_view.cpp panel/derivation_view.h
  panel/form_panel.cpp panel/form_panel.h
  panel/input_row.cpp panel/input_row.h
  panel/link_dialog.cpp panel/link_dialog.h
  panel/message_view.cpp panel/message_view.h
  panel/result_view.cpp panel/result_view.h
  panel/solutions_view.cpp panel/solutions_view.h
  uncertainty/uncertainty_inputs.cpp uncertainty/uncertainty_inputs.h
  uncertainty/uncertainty_view.cpp uncertainty/uncertainty_view.h
  case/case_info_dialog.cpp case/case_info_dialog.h
  case/case_view.cpp case/case_view.h
  annex/annex_panel.cpp annex/annex_panel.h
  annex/annex_picker.cpp annex/annex_picker.h
  annex/annex_table_view.cpp annex/annex_table_view.h
  teaching/errata_demo.cpp teaching/errata_demo.h
  teaching/errata_view.cpp teaching/errata_view.h
  teaching/teaching_entries.cpp teaching/teaching_entries.h
  teaching/verification_view.cpp teaching/verification_view.h
  charts/cdf_chart.cpp charts/cdf_chart.h
  charts/chart_canvas.cpp charts/chart_canvas.h
  charts/chart_legend.cpp charts/chart_legend.h
  charts/chart_style.cpp charts/chart_style.h
  charts/chart_series.cpp charts/chart_series.h
  charts/factor_chart.cpp charts/factor_chart.h
  charts/histogram_chart.cpp charts/histogram_chart.h
  charts/sweep_chart.cpp charts/sweep_chart.h
  charts/tornado_chart.cpp charts/tornado_chart.h
  charts/trajectory_chart.cpp charts/trajectory_chart.h
  charts/verification_chart.cpp charts/verification_chart.h
  widgets/action_icons.cpp widgets/action_icons.h
  widgets/band_bar.cpp widgets/band_bar.h
  widgets/cached_label.cpp widgets/cached_label.h
  widgets/elided_label.cpp widgets/elided_label.h
  widgets/focus_ring.cpp widgets/focus_ring.h
  widgets/formula_view.cpp widgets/formula_view.h
  widgets/panel_title.cpp widgets/panel_title.h
  widgets/retranslating.h
  widgets/symbol_label.cpp widgets/symbol_label.h
)
add_library(crashspeed_ui STATIC ${CRASHSPEED_UI_SOURCES})
add_dependencies(crashspeed_ui crashspeed_git_version)
target_include_directories(crashspeed_ui PUBLIC ${CMAKE_SOURCE_DIR}/ui
                                         PRIVATE ${CRASHSPEED_GENERATED_DIR})
target_link_libraries(crashspeed_ui PUBLIC crashspeed_models crashspeed_core crashspeed_casefile crashspeed_report
                                           Qt6::Widgets Qt6::Charts Qt6::PrintSupport
                                    PRIVATE crashspeed_typeset crashspeed_warnings)
target_compile_definitions(crashspeed_ui PRIVATE QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING)

qt_add_resources(crashspeed_ui crashspeed_resources
  PREFIX /
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES ${CMAKE_SOURCE_DIR}/resources/icons/hicolor/32x32/crashspeed.png
        ${CMAKE_SOURCE_DIR}/resources/icons/hicolor/64x64/crashspeed.png
        ${CMAKE_SOURCE_DIR}/resources/icons/hicolor/256x256/crashspeed.png
        ${CMAKE_SOURCE_DIR}/resources/help/en/guide.html
        ${CMAKE_SOURCE_DIR}/resources/help/zh_CN/guide.html)
