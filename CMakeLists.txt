cmake_minimum_required(VERSION 3.25)
project(pipedem VERSION 0.1.0 DESCRIPTION "Particle-beam coupling: DEM soil and FEM pipe" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(PIPEDEM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(PIPEDEM_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(PIPEDEM_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(PIPEDEM_CONSUMER_TESTS "Test a consumer project against the installed package and add_subdirectory" ${PROJECT_IS_TOP_LEVEL})
option(PIPEDEM_INSTALL "Generate the install target" ${PROJECT_IS_TOP_LEVEL})
option(PIPEDEM_NATIVE "Compile the project's own tests, examples and benchmarks for this machine's CPU (-march=native)" OFF)

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(nanoflann CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(pipedem INTERFACE)
add_library(pipedem::pipedem ALIAS pipedem)
target_include_directories(pipedem INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pipedem INTERFACE cxx_std_20)
target_link_libraries(pipedem INTERFACE Eigen3::Eigen nanoflann::nanoflann OpenMP::OpenMP_CXX)

# For this machine only (AVX2 and FMA where it has them); the results are then not bitwise those of
# a generic build, but still the same for any thread count (test_fma checks it). Consumers choose
# their own flags.
if(PIPEDEM_NATIVE)
  # GCC 12 warns of an uninitialised variable inside its own avx512fintrin.h when Eigen uses
  # AVX-512 (a false positive; our -Werror would stop the build)
  add_compile_options(-march=native -Wno-maybe-uninitialized)
endif()

# Warnings for the project's own programs (not forced on consumers).
add_library(pipedem_warnings INTERFACE)
target_compile_options(pipedem_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

if(PIPEDEM_INSTALL)
  install(TARGETS pipedem EXPORT pipedemTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pipedemTargets NAMESPACE pipedem:: DESTINATION ${CMAKE_INSTALL_DATADIR}/pipedem/cmake)
  configure_package_config_file(cmake/pipedemConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pipedemConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/pipedem/cmake)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pipedemConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pipedemConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pipedemConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_DATADIR}/pipedem/cmake)
endif()

if(PIPEDEM_BUILD_TESTS OR PIPEDEM_BUILD_BENCH)
  include(cmake/PipedemFma.cmake)
endif()

if(PIPEDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PIPEDEM_BUILD_EXAMPLES)
  if(NOT PIPEDEM_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()
if(PIPEDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
