# Hydrostatics engine: hull offsets, inclined-waterplane integrals, floating position, GZ,
# curves of form and their CSV/JSON writers and plots (drawn by vsl_plot). See README.md.
add_library(vsl_hydrostatics STATIC
  offsets.cc
  section.cc
  surface.cc
  pose.cc
  hull.cc
  hydrostatics.cc
  hull_generators.cc
  floating.cc
  gz_curve.cc
  curves_of_form.cc
  lewis.cc
  strip_added_mass.cc
  particulars_hull.cc
)
target_link_libraries(vsl_hydrostatics PUBLIC vsl_base Eigen3::Eigen PRIVATE vsl_plot vsl_io fmt::fmt)

add_executable(hydrostatics_tests
  offsets_test.cc
  section_test.cc
  hull_test.cc
  hydrostatics_test.cc
  wigley_test.cc
  box_barge_test.cc
  exact_bodies_test.cc
  cylinder_test.cc
  floating_test.cc
  gz_curve_test.cc
  curves_of_form_test.cc
  yacht_test.cc
  lewis_test.cc
  strip_added_mass_test.cc
  particulars_hull_test.cc
)
target_link_libraries(hydrostatics_tests PRIVATE vsl_hydrostatics Catch2::Catch2WithMain)
add_test(NAME hydrostatics_tests COMMAND hydrostatics_tests)

# Not a ctest: timings depend on the machine.
add_executable(hydrostatics_bench hydrostatics_bench.cc)
target_link_libraries(hydrostatics_bench PRIVATE vsl_hydrostatics)
