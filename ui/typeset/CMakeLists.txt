# crashspeed_typeset: formulas in a LaTeX subset laid out and painted with
# QPainter (QtGui only, no Widgets: it links Qt6::Gui alone, so a widget header
# included here does not compile). For the formula view and the PDF report.
add_library(crashspeed_typeset STATIC
  tex_tree.cpp tex_tree.h
  tex_parser.cpp tex_parser.h
  plain_text.cpp plain_text.h
  math_style.cpp math_style.h
  fragment.h
  layout_engine.cpp layout_engine.h
  layout_structures.cpp
  delimiter_paths.cpp delimiter_paths.h
  line_breaking.cpp
  formula_cache.cpp
  formula_painter.cpp
  shaped_text.cpp shaped_text.h
  formula_layout.h
)
target_link_libraries(crashspeed_typeset PUBLIC Qt6::Gui PRIVATE crashspeed_warnings)
target_include_directories(crashspeed_typeset PUBLIC ${CMAKE_SOURCE_DIR}/ui)
target_compile_definitions(crashspeed_typeset PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
