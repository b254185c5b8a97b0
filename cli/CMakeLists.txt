# The `vsl` command line: each subcommand parses its arguments, calls the study library
# (study/) and picks the writers of its results.
add_library(vsl_cli STATIC common.cc interruption.cc)
target_compile_definitions(vsl_cli PUBLIC VSL_STDLIB_DIR="${VSL_STDLIB_DIR}")
target_link_libraries(vsl_cli PUBLIC vsl_study)

add_executable(vsl vsl_main.cc cache_command.cc check_command.cc eval_command.cc solve_command.cc simulate_command.cc
  hydrostatics_command.cc)
target_link_libraries(vsl PRIVATE vsl_cli vsl_plot vsl_io CLI11::CLI11 fmt::fmt)
