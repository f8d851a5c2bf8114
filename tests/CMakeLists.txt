# GoogleTest suites under ctest: unit/, physics/ (closed forms, published numbers),
# integration/ (whole commands, MPI). Each file is one executable, so ctest can run them in
# parallel and a failure names the file.
include(GoogleTest)
function(liq_test_dir dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${dir}_${name} ${src})
    target_link_libraries(${dir}_${name} PRIVATE liq_loop liq_ensemble liq_lab liq_measure liq_io liq_dem GTest::gtest_main)
    target_include_directories(${dir}_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${dir}_${name} PRIVATE LIQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      LIQ_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_test(NAME ${dir}/${name} COMMAND ${dir}_${name})
    set_tests_properties(${dir}/${name} PROPERTIES LABELS ${dir} TIMEOUT 1200)
  endforeach()
endfunction()
# `liq` with a test-only effect that crashes or hangs its replica (support/fault_effect.cpp):
# the crash-isolation tests run studies with it, so `liq` itself never carries the fault.
add_executable(liq_faults support/fault_effect.cpp)
target_link_libraries(liq_faults PRIVATE liq_cli liq_lab liq_dem)
set_target_properties(liq_faults PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
liq_test_dir(unit)
liq_test_dir(physics)
liq_test_dir(integration)
# The label `long` marks the lab tests that take minutes each; ctest has no default exclusion,
# so the everyday suite is `ctest --test-dir build --output-on-failure -j2 -LE long` and the long
# tests run with `ctest --test-dir build --output-on-failure -L long`.
# The longer tests start first, so that -j2 overlaps them with the short ones (ctest's own cost
# data exists only after a first run).
# Undrained elastic: the 8000-particle du/dq = 1/3 case (~3-5 min, nearly all of it preparing a
# dense isotropic packing) is `long`; the paper_pfc case (~15 s) stays in the everyday suite.
# GoogleTest reads its filter from GTEST_FILTER (a command-line --gtest_filter overrides it).
set_tests_properties(physics/undrained_elastic_test PROPERTIES COST 50
                     ENVIRONMENT "GTEST_FILTER=-UndrainedElastic.PorePressureIsOneThirdOfTheDeviatorStep")
add_test(NAME physics/undrained_elastic_long
         COMMAND physics_undrained_elastic_test --gtest_filter=UndrainedElastic.PorePressureIsOneThirdOfTheDeviatorStep)
set_tests_properties(physics/undrained_elastic_long PROPERTIES LABELS "physics;long" COST 1000 TIMEOUT 2400)
# The cylinder's density limits (7 preparations of 3.8k spheres), 5 seeds and their frozen-boundary
# holds: ~15 min.
set_tests_properties(physics/consolidation_cylinder_test PROPERTIES LABELS "physics;long" COST 900 TIMEOUT 2400)
# The paired rate and trend studies run 12-18 quick replicas each (~5-8 min under -j2): long.
set_tests_properties(physics/loading_rate_test physics/trends_test PROPERTIES LABELS "physics;long" COST 300)
# The same cylinder as the consolidation test: after it, its density limits are in the cache.
set_tests_properties(physics/loading_fidelity_test PROPERTIES LABELS "physics;long" COST 200
                     DEPENDS physics/consolidation_cylinder_test)
# Restart: the quick replica's cuts in the everyday suite; every effect, law and the cylinder
# (~10 min; the cylinder's density limits come from the consolidation test) are `long`.
# A resumed replica must match the whole one in every group, its cost included: each prepares
# its own specimen (with the cache, whichever ran second would restore it and cost 0 steps).
set_tests_properties(integration/restart_test PROPERTIES COST 60
                     ENVIRONMENT "GTEST_FILTER=Restart.*;LIQ_SPECIMEN_CACHE=off")
add_test(NAME integration/restart_variants_long COMMAND integration_restart_test --gtest_filter=RestartVariants.*)
set_tests_properties(integration/restart_variants_long PROPERTIES LABELS "integration;long" COST 600 TIMEOUT 3600
                     ENVIRONMENT "LIQ_SPECIMEN_CACHE=off"
                     DEPENDS physics/consolidation_cylinder_test)
# The uncalibrated quick material's density limits (~1M steps, ~30 s) are computed once, by a
# one-cycle run of configs/quick_uncalibrated.yaml, and cached for every test that prepares a
# specimen of it (that config and monotonic_cu): without the fixture, each of those that -j2
# starts beside it would compute them too. (configs/quick.yaml, the calibrated material, ships
# its limits frozen: its run measures none.)
add_test(NAME integration/quick_limits
         COMMAND liq run ${PROJECT_SOURCE_DIR}/configs/quick_uncalibrated.yaml -q
                 -o ${PROJECT_BINARY_DIR}/test-quick-limits.h5 --set cache_dir=${PROJECT_BINARY_DIR}/test-cache
                 --set loading.cycles=1)
set_tests_properties(integration/quick_limits PROPERTIES LABELS integration COST 1000 FIXTURES_SETUP quick_limits)
set_tests_properties(integration/quick_cyclic_test PROPERTIES COST 600)
set_tests_properties(integration/ensemble_test integration/precision_target_test integration/study_file_test
                     integration/interruption_test integration/restart_test integration/exit_codes_test
                     integration/monotonic_cu_test physics/consolidation_periodic_test physics/undrained_elastic_test
                     integration/preparation_test PROPERTIES FIXTURES_REQUIRED quick_limits)
set_tests_properties(integration/preparation_test PROPERTIES COST 60)
# MPI: every ensemble run is `mpirun -np 1..3` of the built liq, started by the test itself. The
# ensemble tests are three executables (determinism and durability, the precision target,
# faults), so that -j2 spreads their ~8 CPU-min instead of queuing the suite behind one of them.
set_tests_properties(integration/ensemble_test PROPERTIES COST 500 TIMEOUT 2400)
set_tests_properties(integration/precision_target_test PROPERTIES COST 400 TIMEOUT 2400)
set_tests_properties(integration/study_file_test PROPERTIES COST 200)
# Its cases kill and resume replicas mid-run: each prepares its specimen, so that a replica
# lasts long enough to be caught (the specimen cache would restore it from an earlier case).
set_tests_properties(integration/interruption_test PROPERTIES COST 150 ENVIRONMENT "LIQ_SPECIMEN_CACHE=off")
# The rest by their cost, longest first (without a cost they start in name order, and a
# minute-long test last in the queue runs alone at the end).
set_tests_properties(physics/energy_ledger_test PROPERTIES COST 110)
set_tests_properties(physics/energy_conservation_test PROPERTIES COST 100)
set_tests_properties(physics/drainage_test integration/monotonic_cu_test PROPERTIES COST 65)
set_tests_properties(physics/consolidation_periodic_test PROPERTIES COST 40)
# liq calibrate: the refusals in the everyday suite (~6 s); the recovery of a rolling friction
# (~40 trials of 2 quick monotonic replicas under mpirun -np 2, ~4 min) is `long`.
set_tests_properties(integration/calibrate_test PROPERTIES ENVIRONMENT "GTEST_FILTER=Calibrate.*")
add_test(NAME integration/calibrate_recovery_long COMMAND integration_calibrate_test --gtest_filter=CalibrateLong.*)
set_tests_properties(integration/calibrate_recovery_long PROPERTIES LABELS "integration;long" COST 300 TIMEOUT 2400)
# liq report (analysis/, Python): the report of a study with every kind of outcome, its files and
# table numbers against the study file (~30 s: a 3-cycle study of the quick replica), then the
# page in headless Chromium (skipped, with the reason, where Chromium cannot run).
add_test(NAME integration/report_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/report_test.py ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/test-report)
set_tests_properties(integration/report_test PROPERTIES LABELS integration COST 120 TIMEOUT 600
                     FIXTURES_REQUIRED quick_limits FIXTURES_SETUP report_dir)
add_test(NAME integration/report_browser_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/report_check.py
                 ${CMAKE_CURRENT_BINARY_DIR}/test-report/report_marks.h5 ${CMAKE_CURRENT_BINARY_DIR}/test-report/report
                 --browser)
set_tests_properties(integration/report_browser_test PROPERTIES LABELS integration FIXTURES_REQUIRED report_dir
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
# liq report on a loop file: a tiny real liq synth and liq loop (~30 s), the report's files, numbers
# and marks, then its page in headless Chromium.
add_test(NAME integration/report_loop_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/report_loop_test.py ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/test-report-loop)
set_tests_properties(integration/report_loop_test PROPERTIES LABELS integration COST 60 TIMEOUT 600
                     FIXTURES_REQUIRED quick_limits FIXTURES_SETUP report_loop_dir)
add_test(NAME integration/report_loop_browser_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/report_check.py
                 ${CMAKE_CURRENT_BINARY_DIR}/test-report-loop/loop.h5 ${CMAKE_CURRENT_BINARY_DIR}/test-report-loop/report
                 --browser)
set_tests_properties(integration/report_loop_browser_test PROPERTIES LABELS integration
                     FIXTURES_REQUIRED report_loop_dir SKIP_RETURN_CODE 77 TIMEOUT 300)
