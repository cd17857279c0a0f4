# Test suites: unit (fast, also run under sanitizers), verification (physics against exact or
# published answers), mpi (run on 2 ranks), cli (the undex driver's behaviour on bad input).
include(GoogleTest)

# The system python3 (Debian's, with python3-numpy and python3-h5py), not whatever is first on PATH.
find_program(UNDEX_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(MPIEXEC_ARGS --oversubscribe)
set(UNDEX_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

function(undex_gtest_suite name dir label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp ${sources})
  target_link_libraries(${name} PRIVATE undex_lib GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} ENVIRONMENT "${UNDEX_TEST_ENV}")
endfunction()

undex_gtest_suite(unit_tests unit unit)
undex_gtest_suite(verification_tests verification verification)

# MPI suite: every test runs on 2 ranks (and on 1, so both paths are exercised).
file(GLOB mpi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
if(mpi_sources)
  add_executable(mpi_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp ${mpi_sources})
  target_link_libraries(mpi_tests PRIVATE undex_lib GTest::gtest)
  target_include_directories(mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(np 1 2)
    add_test(NAME mpi_tests_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_ARGS}
                     $<TARGET_FILE:mpi_tests>)
    set_tests_properties(mpi_tests_np${np} PROPERTIES LABELS mpi ENVIRONMENT "${UNDEX_TEST_ENV}")
  endforeach()
endif()

# Driver tests: each line of tests/cli/*.cases is "name | expected message regex | arguments";
# the case passes when undex exits with status 1 and prints exactly one error line matching it.
file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cases)
# An edited case file re-runs the configuration (its lines are the tests' commands).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_files})
foreach(case_file ${case_files})
  get_filename_component(group ${case_file} NAME_WE)
  file(STRINGS ${case_file} lines REGEX "^[^#].*\\|.*\\|")
  foreach(line ${lines})
    string(REPLACE "|" ";" fields "${line}")
    list(GET fields 0 case_name)
    list(GET fields 1 expected)
    list(GET fields 2 arguments)
    string(STRIP "${case_name}" case_name)
    string(STRIP "${expected}" expected)
    string(STRIP "${arguments}" arguments)
    separate_arguments(arguments UNIX_COMMAND "${arguments}")
    add_test(NAME cli_${group}_${case_name}
             COMMAND ${UNDEX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.py $<TARGET_FILE:undex>
                     "${expected}" ${arguments}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cli_${group}_${case_name} PROPERTIES LABELS cli
                         ENVIRONMENT "${UNDEX_TEST_ENV};UNDEX_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  endforeach()
endforeach()

# Scenario tests that drive the undex binary end to end (restart, rank agreement, ...):
# every tests/scenario/*.py is run with the undex path, mpiexec path and source dir.
file(GLOB scenario_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.py)
list(FILTER scenario_scripts EXCLUDE REGEX "/_[^/]*$")  # _*.py are shared helpers
foreach(script ${scenario_scripts})
  get_filename_component(script_name ${script} NAME_WE)
  add_test(NAME scenario_${script_name}
           COMMAND ${UNDEX_PYTHON} ${script} --undex $<TARGET_FILE:undex> --mpiexec ${MPIEXEC_EXECUTABLE}
                   --source-dir ${CMAKE_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(scenario_${script_name} PROPERTIES LABELS scenario
                       ENVIRONMENT "${UNDEX_TEST_ENV}")
endforeach()

# Formatting: every C++ file of the project follows .clang-format (clang-format 14, Debian's).
find_program(UNDEX_CLANG_FORMAT clang-format)
if(UNDEX_CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${UNDEX_CLANG_FORMAT}
                   -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
  set_tests_properties(format_check PROPERTIES LABELS format)
endif()
