# crashspeed_core: the calculation core. Pure C++20 + Eigen, no Qt.
add_library(crashspeed_core STATIC
  annex_b.cpp annex_b.h
  band.cpp band.h band_search.h
  chain.cpp chain.h
  batista.cpp batista.h
  derivation.cpp derivation.h
  derivation_formula.cpp
  errata.cpp errata.h
  expr.cpp expr.h
  expr_parse.cpp
  expr_render.cpp
  expr_symbols.cpp
  form.cpp form.h
  forms_batista.cpp forms_batista_common.h
  forms_batista_derivation.cpp forms_batista_derivation.h
  forms_batista_flight.cpp
  forms_batista_flight_derivation.cpp
  forms_batista_throw.cpp
  forms_batista_throw_derivation.cpp
  forms_gbt.cpp forms_gbt_common.h
  forms_gbt_braking.cpp
  forms_gbt_pedestrian.cpp
  forms_gbt_single_vehicle.cpp
  forms_gbt_two_wheelers.cpp
  forms_gbt_vehicles.cpp
  gbt.cpp gbt.h
  message.cpp message.h
  montecarlo.cpp montecarlo.h montecarlo_internal.h
  montecarlo_bounded.cpp
  montecarlo_sampling.cpp
  montecarlo_statistics.cpp
  polynomial.cpp polynomial.h
  registry.cpp registry.h
  tr.h units.h
  value_parse.cpp value_parse.h
  verification.cpp verification.h
)
target_include_directories(crashspeed_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crashspeed_core PRIVATE crashspeed_warnings Eigen3::Eigen)
set_target_properties(crashspeed_core PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
find_package(Threads REQUIRED)
target_link_libraries(crashspeed_core PUBLIC Threads::Threads)
