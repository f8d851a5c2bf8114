# One library per layer (DESIGN.md section 2); dependencies flow one way:
# cli -> loop -> ensemble -> lab -> measure -> dem; io and stats are leaves.
# The engine is an OBJECT library: laws and effects register themselves from their own files,
# and an object library keeps every registrar in the link.
file(GLOB LIQ_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dem/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/dem/models/*.cpp)
add_library(liq_dem OBJECT ${LIQ_DEM_SOURCES})
target_include_directories(liq_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(liq_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

file(GLOB LIQ_STATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stats/*.cpp)
add_library(liq_stats STATIC ${LIQ_STATS_SOURCES})
target_include_directories(liq_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liq_stats PUBLIC GSL::gsl)

file(GLOB LIQ_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(liq_io STATIC ${LIQ_IO_SOURCES})
target_link_libraries(liq_io PUBLIC liq_dem yaml-cpp hdf5::hdf5)

file(GLOB LIQ_MEASURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/measure/*.cpp)
add_library(liq_measure STATIC ${LIQ_MEASURE_SOURCES})
target_link_libraries(liq_measure PUBLIC liq_dem liq_stats)

file(GLOB LIQ_LAB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lab/*.cpp)
# OBJECT, as the engine: drainage laws register themselves from their own files.
add_library(liq_lab OBJECT ${LIQ_LAB_SOURCES})
target_link_libraries(liq_lab PUBLIC liq_measure liq_dem liq_io liq_stats)

file(GLOB LIQ_ENSEMBLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ensemble/*.cpp)
add_library(liq_ensemble STATIC ${LIQ_ENSEMBLE_SOURCES})
target_link_libraries(liq_ensemble PUBLIC liq_lab liq_io liq_stats MPI::MPI_CXX Threads::Threads)

# Measured data, their checks, calibration and the loop (DESIGN.md section 6).
file(GLOB LIQ_LOOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loop/*.cpp)
add_library(liq_loop STATIC ${LIQ_LOOP_SOURCES})
target_link_libraries(liq_loop PUBLIC liq_ensemble liq_io liq_stats)

file(GLOB LIQ_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
# OBJECT: the tests link the same commands with a fault-injecting effect (tests/CMakeLists.txt).
# An executable takes an OBJECT library's objects (the registrars) only when it names it itself.
add_library(liq_cli OBJECT ${LIQ_CLI_SOURCES})
target_link_libraries(liq_cli PUBLIC liq_loop liq_ensemble liq_lab liq_io liq_dem CLI11::CLI11)
# liq report runs analysis/report.py; where the source tree's analysis/ is, if not beside build/.
target_compile_definitions(liq_cli PRIVATE LIQ_ANALYSIS_DIR="${PROJECT_SOURCE_DIR}/analysis")
add_executable(liq)
target_link_libraries(liq PRIVATE liq_cli liq_lab liq_dem)
set_target_properties(liq PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
