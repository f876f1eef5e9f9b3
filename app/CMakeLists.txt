# crashspeed-cli: the headless tool (QtCore only).
add_executable(crashspeed-cli
  cli_main.cpp
  cli_commands.cpp cli_commands.h cli_batch.cpp
  cli_inputs.cpp cli_inputs.h
  cli_json.cpp cli_json.h
  cli_csv.cpp cli_csv.h
  cli_montecarlo.cpp cli_montecarlo.h
  cli_case.cpp cli_case.h
)
add_dependencies(crashspeed-cli crashspeed_git_version)
target_include_directories(crashspeed-cli PRIVATE ${CRASHSPEED_GENERATED_DIR})
target_link_libraries(crashspeed-cli PRIVATE crashspeed_core crashspeed_report crashspeed_warnings Qt6::Core)

if(CRASHSPEED_BUILD_GUI)
  add_executable(crashspeed WIN32 gui_main.cpp)
  add_dependencies(crashspeed crashspeed_git_version)
  target_include_directories(crashspeed PRIVATE ${CRASHSPEED_GENERATED_DIR})
  target_link_libraries(crashspeed PRIVATE crashspeed_ui crashspeed_core crashspeed_warnings Qt6::Widgets)
  set_target_properties(crashspeed PROPERTIES OUTPUT_NAME crashspeed)
endif()

install(TARGETS crashspeed-cli RUNTIME)
if(CRASHSPEED_BUILD_GUI)
  install(TARGETS crashspeed RUNTIME)
endif()
