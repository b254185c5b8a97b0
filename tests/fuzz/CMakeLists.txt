# The front end under a seeded mutation fuzzer (fuzz_test.cc): in process through the checker
# and both back ends, and through the vsl executable. Three ctests so that they run side by side.
add_executable(fuzz_test fuzz_test.cc mutator.cc)
target_link_libraries(fuzz_test PRIVATE vsl_study Catch2::Catch2WithMain)
target_compile_definitions(fuzz_test PRIVATE VSL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VSL_BINARY="$<TARGET_FILE:vsl>")
add_dependencies(fuzz_test vsl)
foreach(part check eval exec)
  add_test(NAME fuzz/${part} COMMAND fuzz_test "[${part}]")
endforeach()
# fuzz/exec runs the vsl executable: the build tree's compiled-code cache, not the user's.
get_property(vsl_fuzz_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${vsl_fuzz_tests} APPEND PROPERTY ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-code-cache")
