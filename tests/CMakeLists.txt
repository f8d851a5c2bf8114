# GoogleTest suites under ctest: unit/, physics/ (closed forms, published numbers),
# integration/ (whole commands, MPI). Each file is one executable, so ctest can run them in
# parallel and a failure names the file.
include(GoogleTest)
function(liq_test_dir dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${dir}_${name} ${src})
    target_link_libraries(${dir}_${name} PRIVATE liq_ensemble liq_lab liq_measure liq_io liq_dem GTest::gtest_main)
    target_include_directories(${dir}_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${dir}_${name} PRIVATE LIQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      LIQ_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_test(NAME ${dir}/${name} COMMAND ${dir}_${name})
    set_tests_properties(${dir}/${name} PROPERTIES LABELS ${dir} TIMEOUT 1200)
  endforeach()
endfunction()
liq_test_dir(unit)
liq_test_dir(physics)
liq_test_dir(integration)
# The long lab tests start first, so that -j2 overlaps them with the short ones (ctest's own
# cost data exists only after a first run).
set_tests_properties(physics/undrained_elastic_test PROPERTIES COST 1000 TIMEOUT 2400)
# The cylinder's density limits (7 preparations of 3.8k spheres) and 5 seeds: ~10 min.
set_tests_properties(physics/consolidation_cylinder_test PROPERTIES COST 900 TIMEOUT 2400)
set_tests_properties(physics/loading_rate_test physics/trends_test PROPERTIES COST 300)
# The same cylinder as the consolidation test: after it, its density limits are in the cache.
set_tests_properties(physics/loading_fidelity_test PROPERTIES COST 100 DEPENDS physics/consolidation_cylinder_test)
# MPI: every ensemble run is `mpirun -np 1..3` of the built liq, started by the test itself.
set_tests_properties(integration/ensemble_test PROPERTIES COST 500 TIMEOUT 2400 DEPENDS integration/quick_cyclic_test)
