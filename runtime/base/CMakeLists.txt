# vsl_base: the vocabulary the runtime libraries share: angle and unit constants (units.h), the
# state vector's indices and names (state.h), the rigid vessel's mass properties
# (mass_properties.h), the one numeric result table with its CSV and JSON writers
# (table.h), and the one error type (status.h). Below every other library of the runtime but vsl_io, through which the tables
# reach the disk; the study library and the command line use the same definitions.
add_library(vsl_base STATIC mass_properties.cc table.cc)
add_library(vsl::base ALIAS vsl_base)
target_compile_features(vsl_base PUBLIC cxx_std_20)
target_link_libraries(vsl_base PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE vsl_io fmt::fmt)

add_executable(base_tests table_test.cc status_test.cc)
target_link_libraries(base_tests PRIVATE vsl_base fmt::fmt Catch2::Catch2WithMain)
add_test(NAME base_tests COMMAND base_tests)
