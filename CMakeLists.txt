# undex — underwater contact explosion solver (SPH fluid, SPH and FEM shells).
cmake_minimum_required(VERSION 3.18)
project(undex LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(UNDEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UNDEX_BUILD_BENCH "Build the benchmark programs in bench/" ON)
option(UNDEX_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang; docs/reliability.md)" OFF)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# -fopenmp-simd: `#pragma omp simd` in the SPH pair loops; -fno-math-errno: sqrt without an errno
# branch, and -fno-trapping-math: arithmetic may be computed ahead of the selection that uses it
# (nothing here relies on floating-point traps), so those loops have no control flow and
# vectorise also on targets without masked arithmetic (AVX2); values unchanged.
add_compile_options(-Wall -Wextra -fopenmp-simd -fno-math-errno -fno-trapping-math)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3 -march=native)
endif()
if(UNDEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(UNDEX_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# libundex: every .cpp under src/ except the driver's main.
file(GLOB_RECURSE UNDEX_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER UNDEX_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(undex_lib STATIC ${UNDEX_SOURCES})
set_target_properties(undex_lib PROPERTIES OUTPUT_NAME undex)
target_include_directories(undex_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(undex_lib PUBLIC MPI::MPI_CXX PkgConfig::PETSC PkgConfig::HDF5MPI Eigen3::Eigen)
target_compile_definitions(undex_lib PUBLIC UNDEX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(undex src/app/main.cpp)
target_link_libraries(undex PRIVATE undex_lib)

enable_testing()
add_subdirectory(tests)
if(UNDEX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
