# Each QtTest suite is one executable registered with CTest. GUI suites run on
# the offscreen platform with throwaway settings (see tests/README in docs).
set(CRASHSPEED_TEST_RUNTIME ${CMAKE_BINARY_DIR}/test-runtime)
file(MAKE_DIRECTORY ${CRASHSPEED_TEST_RUNTIME})
file(CHMOD ${CRASHSPEED_TEST_RUNTIME} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

function(crashspeed_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE crashspeed_core crashspeed_warnings Qt6::Test ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    CRASHSPEED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CRASHSPEED_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${CRASHSPEED_TEST_RUNTIME};LC_ALL=C.UTF-8"
    TIMEOUT 600)
endfunction()

# The core, the case file, the report and the CLI (no Qt Widgets).
crashspeed_add_test(test_batista SOURCES test_batista.cpp batista_figures.h)
crashspeed_add_test(test_core SOURCES test_core.cpp)
crashspeed_add_test(test_derivation_batista SOURCES test_derivation_batista.cpp batista_figures.h)
crashspeed_add_test(test_bands SOURCES test_bands.cpp)
crashspeed_add_test(test_chain SOURCES test_chain.cpp)
crashspeed_add_test(test_montecarlo SOURCES test_montecarlo.cpp mc_pin_cases.h mc_pin_values.h data/mc_pin_values.json)
crashspeed_add_test(test_verification SOURCES test_verification.cpp)
crashspeed_add_test(test_gbt SOURCES test_gbt.cpp)
crashspeed_add_test(test_gbt_braking SOURCES test_gbt_braking.cpp derivation_checks.h)
crashspeed_add_test(test_derivation SOURCES test_derivation.cpp derivation_checks.h)
crashspeed_add_test(test_annex_b SOURCES test_annex_b.cpp)
crashspeed_add_test(test_wiring SOURCES test_wiring.cpp)
crashspeed_add_test(test_cli SOURCES test_cli.cpp)
add_dependencies(test_cli crashspeed-cli)
target_compile_definitions(test_cli PRIVATE CRASHSPEED_CLI="$<TARGET_FILE:crashspeed-cli>")
crashspeed_add_test(test_independent SOURCES test_independent.cpp)
add_dependencies(test_independent crashspeed-cli)
target_compile_definitions(test_independent PRIVATE CRASHSPEED_CLI="$<TARGET_FILE:crashspeed-cli>")
crashspeed_add_test(test_casefile SOURCES test_casefile.cpp LIBS crashspeed_casefile)
# Chained calculations in a case (#17): links in the file, joint bands, chained Monte Carlo.
crashspeed_add_test(test_case_chain SOURCES test_case_chain.cpp LIBS crashspeed_casefile)
add_dependencies(test_case_chain crashspeed-cli)
target_compile_definitions(test_case_chain PRIVATE CRASHSPEED_CLI="$<TARGET_FILE:crashspeed-cli>")
crashspeed_add_test(test_report SOURCES test_report.cpp LIBS crashspeed_report)
crashspeed_add_test(test_report_chain SOURCES test_report_chain.cpp LIBS crashspeed_report)
crashspeed_add_test(test_safe_write SOURCES test_safe_write.cpp small_disk.h LIBS crashspeed_casefile)
crashspeed_add_test(test_attachment_rule SOURCES test_attachment_rule.cpp LIBS crashspeed_casefile)

# The formula typesetter (QtGui only): parsing, layout, line breaking, painting.
crashspeed_add_test(test_typeset SOURCES test_typeset.cpp test_typeset_layout.cpp typeset_tests/typeset_test.h
                                  typeset_tests/sample_formulas.h LIBS crashspeed_typeset)
target_include_directories(test_typeset PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The typesetter's layout time; with --png DIR it renders the sample formulas.
add_executable(bench_typeset bench/bench_typeset.cpp typeset_tests/sample_formulas.h)
target_include_directories(bench_typeset PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_typeset PRIVATE crashspeed_typeset crashspeed_warnings)

# Benchmarks print figures; they are built but not registered with ctest.
add_executable(bench_core bench/bench_core.cpp)
target_link_libraries(bench_core PRIVATE crashspeed_core crashspeed_warnings)

# libFuzzer targets (clang only): the fuzz preset sets CRASHSPEED_FUZZ=ON.
if(CRASHSPEED_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CRASHSPEED_BUILD_GUI)
  # The view-models without widgets: linked with crashspeed_models alone, so
  # that they build and run without Qt Widgets.
  crashspeed_add_test(test_models SOURCES test_models.cpp LIBS crashspeed_models)
  # Values as typed, read and kept (#15): range notations, kept Annex B bases, unused inputs, panel and case.
  crashspeed_add_test(test_values SOURCES test_values.cpp LIBS crashspeed_models)
  # The window and its panels, through the shared fixture (gui_fixture.h).
  crashspeed_add_test(test_ui SOURCES test_ui.cpp gui_fixture.h LIBS crashspeed_ui)
  # The same suite on a real X server (label xcb): .ci/run runs it under xvfb-run.
  add_test(NAME test_ui_xcb COMMAND test_ui)
  set_tests_properties(test_ui_xcb PROPERTIES LABELS xcb TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CRASHSPEED_TEST_RUNTIME};LC_ALL=C.UTF-8")
  # The panel as a sheet (#15): layout at 1440 × 900 and 1920 × 1080 at 150 %, keyboard, accessible texts.
  crashspeed_add_test(test_ui_layout SOURCES test_ui_layout.cpp gui_fixture.h LIBS crashspeed_ui)
  # The case in the GUI: files, the case view, undo and redo, recovery, exports.
  crashspeed_add_test(test_ui_case SOURCES test_ui_case.cpp gui_fixture.h LIBS crashspeed_ui)
  crashspeed_add_test(test_ui_links SOURCES test_ui_links.cpp gui_fixture.h pedestrian_braking_by_hand.h LIBS crashspeed_ui)
  # Values in the window (#15): ranges typed in one field, an opened case in its panels, unused inputs, kept bases.
  crashspeed_add_test(test_ui_values SOURCES test_ui_values.cpp gui_fixture.h LIBS crashspeed_ui)
  # Files that must not lose data (#18): a full disk, two writers, attachments, reports off the GUI thread.
  crashspeed_add_test(test_ui_files SOURCES test_ui_files.cpp gui_fixture.h small_disk.h LIBS crashspeed_ui)
  # Menus, toolbar and keys: unique accelerators in both languages, no shared key, Save As (#15).
  crashspeed_add_test(test_ui_menus SOURCES test_ui_menus.cpp gui_fixture.h language_rows.h LIBS crashspeed_ui)
  # The user guide: every form's page in both languages, the guide, links, shortcuts, F1 (#15).
  crashspeed_add_test(test_help SOURCES test_help.cpp gui_fixture.h language_rows.h LIBS crashspeed_ui)
  # Accessible names of the shell, Annex B, teaching, Uncertainty and help views, offscreen (#15).
  crashspeed_add_test(test_ui_accessible SOURCES test_ui_accessible.cpp gui_fixture.h language_rows.h LIBS crashspeed_ui)
  # Accessibility through AT-SPI on a real X server (label xcb, #15): every control
  # named, no HTML in a name or description (tests/a11y). English on a GB/T case,
  # Chinese on a case whose first calculation is a Batista form (its throw charts).
  foreach(run "en;gbt-frontal" "zh_CN;batista-fig2")
    list(GET run 0 lang)
    list(GET run 1 example)
    add_test(NAME test_a11y_${lang}_xcb
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/a11y/a11y_check.sh $<TARGET_FILE:crashspeed>
                     ${CMAKE_SOURCE_DIR}/resources/examples/${example}.json ${lang})
    set_tests_properties(test_a11y_${lang}_xcb PROPERTIES LABELS xcb TIMEOUT 120 RUN_SERIAL TRUE)  # one D-Bus session and X client at a time (a parallel run once lost the display)
  endforeach()
  # The keystroke shortcuts of the panel (#14 Speed): warnings and captions paint as plain labels, nothing stale.
  crashspeed_add_test(test_keystroke_views SOURCES test_keystroke_views.cpp gui_fixture.h LIBS crashspeed_ui)
  # The formula view: height for width, font, palette, accessible name, copies.
  crashspeed_add_test(test_formula_view SOURCES test_formula_view.cpp typeset_tests/sample_formulas.h LIBS crashspeed_ui)
  target_include_directories(test_formula_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Teaching and verification: the uncertainty section, the paper verification and the errata views.
  crashspeed_add_test(test_ui_teaching SOURCES test_ui_teaching.cpp LIBS crashspeed_ui)
  # Issue #15: charts' legends and labels, palette, navigator titles, zoom, side panes, Annex picker, uncertainty labels.
  crashspeed_add_test(test_ui_charts SOURCES test_ui_charts.cpp gui_fixture.h LIBS crashspeed_ui)
  # One table of hostile inputs through the CLI and the GUI panel.
  crashspeed_add_test(test_bad_input SOURCES test_bad_input.cpp gui_fixture.h LIBS crashspeed_ui)
  add_dependencies(test_bad_input crashspeed-cli)
  target_compile_definitions(test_bad_input PRIVATE CRASHSPEED_CLI="$<TARGET_FILE:crashspeed-cli>")

  # Benchmarks: built, not registered with CTest (they print figures and
  # assert nothing). bench_bare_window is the start-up reference: a bare Qt
  # Widgets window with one chart.
  add_executable(bench_bare_window bench/bench_bare_window.cpp)
  target_include_directories(bench_bare_window PRIVATE ${CMAKE_SOURCE_DIR}/ui)  # shell/first_frame.h
  target_link_libraries(bench_bare_window PRIVATE crashspeed_warnings Qt6::Widgets Qt6::Charts)
  add_executable(bench_ui bench/bench_ui.cpp)
  target_link_libraries(bench_ui PRIVATE crashspeed_ui crashspeed_core crashspeed_warnings Qt6::Test)
  add_dependencies(bench_ui bench_bare_window crashspeed)
  target_compile_definitions(bench_ui PRIVATE
    CRASHSPEED_GUI="$<TARGET_FILE:crashspeed>"
    CRASHSPEED_BARE_WINDOW="$<TARGET_FILE:bench_bare_window>")
endif()
