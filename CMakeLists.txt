cmake_minimum_required(VERSION 3.25)
project(hvsph VERSION 0.1.0 LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Strict ISO C++ (-std=c++20, not gnu++20) for hvsph's own tests/examples/benchmarks; a parent
# project keeps its own choice.
if(PROJECT_IS_TOP_LEVEL AND NOT DEFINED CMAKE_CXX_EXTENSIONS)
  set(CMAKE_CXX_EXTENSIONS OFF)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(HvsphWarnings)

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
option(HVSPH_USE_OPENMP "Link OpenMP into hvsph::hvsph when it is available" ON)
option(HVSPH_BUILD_TESTS "Build hvsph's unit tests" ${PROJECT_IS_TOP_LEVEL})
option(HVSPH_BUILD_EXAMPLES "Build hvsph's examples" ${PROJECT_IS_TOP_LEVEL})
option(HVSPH_BUILD_BENCHMARKS "Build hvsph's benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(HVSPH_WARNINGS_AS_ERRORS "Treat warnings in hvsph's own tests/examples/benchmarks as errors" OFF)
option(HVSPH_CLANG_TIDY "Add CTest tests (label tidy) that run clang-tidy over the headers" OFF)
option(HVSPH_MPI "Add the target hvsph::mpi (the MPI domain, on Open MPI and Zoltan) and its tests" OFF)
option(HVSPH_VECTOR_PAIRS "Run the symmetric pair pass across SIMD lanes; adds -fno-math-errno -fno-trapping-math to hvsph::hvsph" OFF)

# ---------------------------------------------------------------------------
# Dependencies
# ---------------------------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

set(HVSPH_OPENMP_USED OFF)
if(HVSPH_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    set(HVSPH_OPENMP_USED ON)
  else()
    message(STATUS "hvsph: OpenMP not found, building without it")
  endif()
endif()

# ---------------------------------------------------------------------------
# The header-only library. It carries no compile options of its own (but those of
# HVSPH_VECTOR_PAIRS): only its include directory, the C++20 requirement and its dependencies.
# ---------------------------------------------------------------------------
add_library(hvsph INTERFACE)
add_library(hvsph::hvsph ALIAS hvsph)
target_compile_features(hvsph INTERFACE cxx_std_20)
target_include_directories(hvsph INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hvsph INTERFACE Eigen3::Eigen)
if(HVSPH_OPENMP_USED)
  target_link_libraries(hvsph INTERFACE OpenMP::OpenMP_CXX)
endif()
# The pair pass across lanes (include/hvsph/evaluation/lane_pass.hpp). The compiler vectorises
# its loop only where a square root need not set errno and a select need not keep a floating-point
# trap from firing: the two flags below, which every program built on hvsph::hvsph then takes
# (hvsph reads neither errno nor the floating-point exception flags).
if(HVSPH_VECTOR_PAIRS)
  target_compile_definitions(hvsph INTERFACE HVSPH_VECTOR_PAIRS=1)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(hvsph INTERFACE -fno-math-errno -fno-trapping-math)
  endif()
endif()

# The distributed domain (include/hvsph/mpi.hpp): hvsph::hvsph with MPI's C interface and
# Zoltan (Debian: libopenmpi-dev, libtrilinos-zoltan-dev). Without HVSPH_MPI nothing here is
# looked for, and no header of hvsph::hvsph includes mpi.h.
if(HVSPH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C interface, from C++: not the deprecated C++ bindings
  find_package(MPI REQUIRED COMPONENTS CXX)
  # Zoltan's header and library themselves: Debian's ZoltanConfig.cmake names the development
  # links of Scotch and zlib, which its package does not pull in (the shared library finds them).
  find_path(HVSPH_ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos REQUIRED)
  find_library(HVSPH_ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan REQUIRED)
  add_library(hvsph_mpi INTERFACE)
  add_library(hvsph::mpi ALIAS hvsph_mpi)
  set_target_properties(hvsph_mpi PROPERTIES EXPORT_NAME mpi)
  target_include_directories(hvsph_mpi SYSTEM INTERFACE ${HVSPH_ZOLTAN_INCLUDE_DIR})
  target_link_libraries(hvsph_mpi INTERFACE hvsph::hvsph MPI::MPI_CXX ${HVSPH_ZOLTAN_LIBRARY})
endif()

# ---------------------------------------------------------------------------
# Install / export
# ---------------------------------------------------------------------------
set(HVSPH_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/hvsph"
    CACHE STRING "Where hvsph's CMake package files are installed (relative to the prefix)")
mark_as_advanced(HVSPH_INSTALL_CMAKEDIR)

install(TARGETS hvsph EXPORT hvsph-targets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hvsph-targets
  FILE hvsph-targets.cmake
  NAMESPACE hvsph::
  DESTINATION ${HVSPH_INSTALL_CMAKEDIR})

# hvsph::mpi in a set of its own, which the package config includes where MPI is found (the
# component `mpi`); Zoltan's header and library by the paths this build found.
if(HVSPH_MPI)
  install(TARGETS hvsph_mpi EXPORT hvsph-mpi-targets)
  install(EXPORT hvsph-mpi-targets
    FILE hvsph-mpi-targets.cmake
    NAMESPACE hvsph::
    DESTINATION ${HVSPH_INSTALL_CMAKEDIR})
endif()

configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/hvsph-config.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/hvsph-config.cmake"
  INSTALL_DESTINATION ${HVSPH_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/hvsph-config-version.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/hvsph-config.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/hvsph-config-version.cmake"
  DESTINATION ${HVSPH_INSTALL_CMAKEDIR})

# ---------------------------------------------------------------------------
# Project-internal targets (never built when hvsph is a subproject by default)
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS OR HVSPH_BUILD_EXAMPLES OR HVSPH_BUILD_BENCHMARKS)
  add_subdirectory(examples/scheme-runs)
endif()
if(HVSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HVSPH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HVSPH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
