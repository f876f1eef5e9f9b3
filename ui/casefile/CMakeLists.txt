# crashspeed_casefile: the case model and its JSON file format (QtCore only).
add_library(crashspeed_casefile STATIC
  case_model.cpp case_model.h
  case_json.h case_keys.h json_text.cpp
  case_json_write.cpp case_json_read.cpp case_json_scan.cpp
  case_validate.cpp case_check.cpp case_check.h
  case_io.cpp case_io.h
  case_eval.cpp case_eval.h
  case_chain.cpp case_chain.h
  case_text.cpp case_text.h
  input_use.cpp input_use.h
  derivation_text.cpp derivation_text.h
  case_export.cpp case_export.h
  safe_file.cpp safe_file.h
  attachment_rule.cpp attachment_rule.h
)
add_dependencies(crashspeed_casefile crashspeed_git_version)
target_link_libraries(crashspeed_casefile PUBLIC crashspeed_core Qt6::Core PRIVATE crashspeed_warnings)
target_include_directories(crashspeed_casefile PUBLIC ${CMAKE_SOURCE_DIR}/ui
                                               PRIVATE ${CRASHSPEED_GENERATED_DIR})
target_compile_definitions(crashspeed_casefile PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
