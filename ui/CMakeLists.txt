# crashspeed_ui: widgets, panels, charts and view-models (static library).
add_library(crashspeed_ui STATIC placeholder.cpp)
target_link_libraries(crashspeed_ui PUBLIC crashspeed_core Qt6::Widgets Qt6::Charts PRIVATE crashspeed_warnings)
