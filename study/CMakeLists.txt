# The application library: a checked program and a study in, typed results out. It reads a
# study against a compiled vessel into a plan (study_plan, by the keys declared in study_keys),
# runs it (stationary_run with the trim optimiser, instationary_run), builds the polar, and
# writes result tables. It knows nothing of the command line: cli/ parses arguments, calls it
# and picks the writers.
add_library(vsl_study STATIC names.cc force_model_adapter.cc hull_functions.cc vessel_setup.cc study_plan.cc study_keys.cc
  stationary_run.cc instationary_run.cc trim_optimizer.cc result_table.cc polar.cc stationary_table.cc study_loader.cc
  instationary_series.cc vessel_hull.cc approach.cc playback.cc quantity_range.cc study_check.cc
  tack_schedule.cc native_modules.cc force_link.cc vmg_optimum.cc track_wind_model.cc)
# Public: what the study headers include (plans and results name compiler, core, hydrostatics
# and manoeuvre types). Private: what only its own files use.
target_link_libraries(vsl_study
  PUBLIC vsl_base vsl_compiler vsl_core vsl_hydrostatics vsl_manoeuvre nlohmann_json::nlohmann_json
  PRIVATE vsl_plot vsl_io NLopt::nlopt fmt::fmt ${CMAKE_DL_LIBS})
# libzmq is not linked: force_link.cc opens it by its soname when a link module is used (its
# header gives the declarations), so that a run without a link does not load it and the 13
# libraries it needs. The soname is the library's ABI version (5 since ZeroMQ 4.0).
target_include_directories(vsl_study PRIVATE ${ZMQ_INCLUDE_DIRS})
target_compile_definitions(vsl_study PRIVATE VSL_ZMQ_SONAME="libzmq.so.5")

add_executable(study_tests quantity_range_test.cc study_keys_test.cc vmg_optimum_test.cc polar_test.cc)
target_link_libraries(study_tests PRIVATE vsl_study Catch2::Catch2WithMain)
target_compile_definitions(study_tests PRIVATE VSL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME study_tests COMMAND study_tests)
