cmake_minimum_required(VERSION 3.20)
project(liq VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Bitwise reproducibility matters more than the last few percent: no -ffast-math and no
# floating-point contraction, so a binary gives the same bits on every run. -fno-math-errno
# lets sqrt stay a single (vector) instruction; nothing here reads errno after math calls.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
# An Eigen vector left uninitialised reads NaN instead of stack garbage, so such a bug fails
# loudly (and identically on every run) instead of silently changing results.
add_compile_definitions(EIGEN_INITIALIZE_MATRICES_BY_NAN)
# The contact loop runs four contacts per SIMD instruction: AVX2 (x86-64-v3) by default, which
# any x86 machine of the last decade has and valgrind understands; LIQ_MARCH=native gains ~5%.
set(LIQ_MARCH "x86-64-v3" CACHE STRING "value of -march (empty: compiler default)")
if(LIQ_MARCH)
  add_compile_options(-march=${LIQ_MARCH})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GSL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)  # threads within a replica (GCC's libgomp)

configure_file(src/version.hpp.in ${CMAKE_BINARY_DIR}/generated/liq/version.hpp @ONLY)

add_subdirectory(src)
add_subdirectory(bench/coverage)

enable_testing()
add_subdirectory(tests)
