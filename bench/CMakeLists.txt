# Benchmarks: run by hand (`build/bench/vsl_bench`), never by ctest.
add_library(vsl_hand_written STATIC hand_written.cc hand_written_mariner.cc)
# The baseline is compiled at -O2 whatever the build type, to be set beside the JIT's optimised code.
target_compile_options(vsl_hand_written PRIVATE -O2)

add_executable(hand_written_mariner hand_written_mariner_main.cc)
target_link_libraries(hand_written_mariner PRIVATE vsl_hand_written)

add_executable(vsl_bench vsl_bench.cc)
target_link_libraries(vsl_bench PRIVATE vsl_study vsl_hand_written fmt::fmt)
target_compile_definitions(vsl_bench PRIVATE VSL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" VSL_BINARY="$<TARGET_FILE:vsl>"
  HAND_WRITTEN_MARINER="$<TARGET_FILE:hand_written_mariner>" VSL_BENCH_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  VSL_NATIVE_MODULE_DIR="${CMAKE_BINARY_DIR}/models/native" FAKE_BALANCE_EXE="$<TARGET_FILE:fake_balance>")
# The link section's peer is the tests' fake balance (tests/link/fake_balance.cc).
add_dependencies(vsl_bench vsl hand_written_mariner drogue fake_balance)
if(TARGET clarke_hull)
  add_dependencies(vsl_bench clarke_hull)
endif()
