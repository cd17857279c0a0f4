# libFuzzer harnesses of the input readers (configured with -DUNDEX_FUZZ=ON and clang, in a build
# directory of their own; see docs/reliability.md). Only the sources the readers need are built,
# instrumented for coverage and under AddressSanitizer + UndefinedBehaviorSanitizer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UNDEX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

set(UNDEX_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
add_library(undex_fuzz_readers STATIC
            ${CMAKE_SOURCE_DIR}/src/core/error.cpp
            ${CMAKE_SOURCE_DIR}/src/core/options.cpp
            ${CMAKE_SOURCE_DIR}/src/fem/gmsh_reader.cpp
            ${CMAKE_SOURCE_DIR}/src/fem/shell_mesh.cpp
            ${CMAKE_SOURCE_DIR}/src/io/checkpoint.cpp
            ${CMAKE_SOURCE_DIR}/src/io/hdf5_io.cpp)
target_include_directories(undex_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(undex_fuzz_readers PUBLIC MPI::MPI_CXX PkgConfig::PETSC PkgConfig::HDF5MPI)
target_compile_options(undex_fuzz_readers PRIVATE ${UNDEX_FUZZ_FLAGS})

foreach(harness gmsh options_file checkpoint)
  add_executable(fuzz_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${harness}.cpp)
  target_compile_options(fuzz_${harness} PRIVATE ${UNDEX_FUZZ_FLAGS})
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${harness} PRIVATE undex_fuzz_readers)
endforeach()
