# slamsph: multiphase Riemann-SPH for slamming with air cushions.
cmake_minimum_required(VERSION 3.25)
project(slamsph VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -march=native: the build runs on the machine that runs it (make verify builds in place).
# valgrind (callgrind instruction counts in make bench) cannot run AVX-512 code: SLAMSPH_MARCH=x86-64-v3 then.
set(SLAMSPH_MARCH "native" CACHE STRING "value of -march for Release builds")
# -fno-math-errno: sqrt in the pair loops vectorises (nothing here reads errno after a math call).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=${SLAMSPH_MARCH} -fno-math-errno -DNDEBUG")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# the solver hash's normaliser: a source file's tokens without comments and whitespace (tools/)
add_executable(slamsph_normalise ${CMAKE_SOURCE_DIR}/tools/normalise_source.cpp)
# git sha and solver hash stamped into every output (re-read at each build)
add_custom_target(version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DNORMALISE=$<TARGET_FILE:slamsph_normalise> -DOUT=${CMAKE_BINARY_DIR}/generated/version.hpp
          -DOUT_CPP=${CMAKE_BINARY_DIR}/generated/version.cpp -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.hpp ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_dependencies(version_header slamsph_normalise)

function(slamsph_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
endfunction()

# ---- the engine's library: physics, numerics, case files, builders, outputs ----------------------
file(GLOB_RECURSE SLAMSPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/*.cpp)
list(FILTER SLAMSPH_CORE_SOURCES EXCLUDE REGEX "/solver/(app|harness)/")
add_library(slamsph_core STATIC ${SLAMSPH_CORE_SOURCES} ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_dependencies(slamsph_core version_header)
target_include_directories(slamsph_core PUBLIC ${CMAKE_SOURCE_DIR}/solver ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(slamsph_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX GSL::gsl tomlplusplus::tomlplusplus
                      ${HDF5_C_LIBRARIES})
target_include_directories(slamsph_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
slamsph_warnings(slamsph_core)

# ---- the check harness and report writing (check records, baselines, convergence measures, LaTeX tables) --------
file(GLOB SLAMSPH_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/harness/*.cpp)
add_library(slamsph_harness STATIC ${SLAMSPH_HARNESS_SOURCES})
target_link_libraries(slamsph_harness PUBLIC slamsph_core)
slamsph_warnings(slamsph_harness)

# ---- exact solutions (also a user library) -----------------------------------------------------
file(GLOB SLAMSPH_EXACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/exact/*.cpp)
if(NOT SLAMSPH_EXACT_SOURCES)
  message(FATAL_ERROR "verification/exact/*.cpp not found: the exact-solution library is part of the build")
endif()
add_library(slamsph_exact STATIC ${SLAMSPH_EXACT_SOURCES})
target_include_directories(slamsph_exact PUBLIC ${CMAKE_SOURCE_DIR}/verification)
target_link_libraries(slamsph_exact PUBLIC slamsph_core GSL::gsl)
slamsph_warnings(slamsph_exact)

# ---- CLI ---------------------------------------------------------------------------------------
# the signal and data measures of the validation checks: a library of their own, unit-tested
add_library(slamsph_measures STATIC ${CMAKE_SOURCE_DIR}/solver/app/validate_data.cpp)
target_link_libraries(slamsph_measures PUBLIC slamsph_harness slamsph_core)
slamsph_warnings(slamsph_measures)
file(GLOB SLAMSPH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/app/*.cpp)
list(REMOVE_ITEM SLAMSPH_APP_SOURCES ${CMAKE_SOURCE_DIR}/solver/app/validate_data.cpp)
add_executable(slamsph ${SLAMSPH_APP_SOURCES})
target_link_libraries(slamsph PRIVATE slamsph_measures slamsph_harness slamsph_core slamsph_exact)
target_compile_definitions(slamsph PRIVATE SLAMSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
slamsph_warnings(slamsph)

# ---- tests -------------------------------------------------------------------------------------
enable_testing()
set(SLAMSPH_CHECK_DIR ${CMAKE_BINARY_DIR}/verify/checks CACHE PATH "where check records are written")

# unit tests: verification/unit/test_*.cpp, one Boost.Test executable (and CTest test) each
file(GLOB SLAMSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/unit/test_*.cpp)
foreach(src ${SLAMSPH_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE slamsph_measures slamsph_harness slamsph_core slamsph_exact Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK SLAMSPH_SUITE="${name}" SLAMSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             SLAMSPH_NORMALISE="$<TARGET_FILE:slamsph_normalise>")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  slamsph_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} --log_level=message)
  set_tests_properties(${name} PROPERTIES LABELS unit ENVIRONMENT "SLAMSPH_CHECK_DIR=${SLAMSPH_CHECK_DIR}")
endforeach()
# the case-file reference page is the output of `slamsph keys --markdown` (docs/user/case-file.md)
add_test(NAME case_file_keys COMMAND slamsph keys --check ${CMAKE_SOURCE_DIR}/docs/user/case-file.md)
set_tests_properties(case_file_keys PROPERTIES LABELS unit ENVIRONMENT "SLAMSPH_CHECK_DIR=${SLAMSPH_CHECK_DIR}")

# verification studies: verification/studies/<name>.cpp, each an executable that writes data files
# under build/verify/<name>/ and check records, and returns non-zero when a check fails.
file(GLOB SLAMSPH_STUDIES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/studies/*.cpp)
foreach(src ${SLAMSPH_STUDIES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(study_${name} ${src})
  target_link_libraries(study_${name} PRIVATE slamsph_measures slamsph_harness slamsph_core slamsph_exact)
  target_include_directories(study_${name} PRIVATE ${CMAKE_SOURCE_DIR}/solver)
  slamsph_warnings(study_${name})
  add_test(NAME ${name} COMMAND study_${name} --out ${CMAKE_BINARY_DIR}/verify/${name}
           --case-dir ${CMAKE_SOURCE_DIR}/verification/${name})
  # a study whose folder holds a file named FULL is long: it runs in `make verify-full` only (label verify_full)
  if(EXISTS ${CMAKE_SOURCE_DIR}/verification/${name}/FULL)
    set(label verify_full)
  else()
    set(label verify)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${label} ENVIRONMENT "SLAMSPH_CHECK_DIR=${SLAMSPH_CHECK_DIR}")
endforeach()
# wedge_entry's make verify-full tier (the 1 mm rungs and the variants) runs about 1.5 h on 2 cores
set_tests_properties(wedge_entry PROPERTIES TIMEOUT 10800)

# ---- benchmarks (make bench) -------------------------------------------------------------------
file(GLOB SLAMSPH_BENCH CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(src ${SLAMSPH_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE slamsph_core)
  target_include_directories(bench_${name} PRIVATE ${CMAKE_SOURCE_DIR}/solver)
  slamsph_warnings(bench_${name})
endforeach()
