# Run with `cmake -P`. Builds and runs the consumer project of the docs
# (docs/consumer-example, CONSUMER_SOURCE_DIR) against hvsph, exactly as a user would:
#   MODE=install           install HVSPH_BUILD_DIR into WORK_DIR/prefix, find_package from there
#                          (and check that the package config found is the one installed there)
#   MODE=add_subdirectory  -DHVSPH_SOURCE_DIR=<hvsph source> (and check that hvsph as a
#                          subproject builds none of its own tests, examples or benchmarks)
# Also: WORK_DIR, CXX_COMPILER, and optionally CXX_FLAGS, EXE_LINKER_FLAGS, BUILD_TYPE,
# GENERATOR.
cmake_minimum_required(VERSION 3.25)

foreach(var IN ITEMS MODE CONSUMER_SOURCE_DIR WORK_DIR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: ${var} must be set")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

set(build_dir "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(configure_args
  -S "${CONSUMER_SOURCE_DIR}"
  -B "${build_dir}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}")
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()

if(MODE STREQUAL "install")
  if(NOT HVSPH_BUILD_DIR)
    message(FATAL_ERROR "run_consumer.cmake: HVSPH_BUILD_DIR must be set for MODE=install")
  endif()
  set(prefix "${WORK_DIR}/prefix")
  message(STATUS "Installing ${HVSPH_BUILD_DIR} to ${prefix}")
  execute_process(
    COMMAND "${CMAKE_COMMAND}" --install "${HVSPH_BUILD_DIR}" --prefix "${prefix}"
    COMMAND_ERROR_IS_FATAL ANY)
  list(APPEND configure_args "-DCMAKE_PREFIX_PATH=${prefix}")
elseif(MODE STREQUAL "add_subdirectory")
  if(NOT HVSPH_SOURCE_DIR)
    message(FATAL_ERROR "run_consumer.cmake: HVSPH_SOURCE_DIR must be set for MODE=add_subdirectory")
  endif()
  list(APPEND configure_args "-DHVSPH_SOURCE_DIR=${HVSPH_SOURCE_DIR}")
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown MODE '${MODE}'")
endif()

# A build with HVSPH_MPI (-DEXPECT_MPI=ON) installs hvsph::mpi: a project that asks for the
# component `mpi` finds it, linking MPI's C interface (configured only: what it links is the
# check; the MPI tests build the domain's code).
if(MODE STREQUAL "install" AND EXPECT_MPI)
  set(mpi_project "${WORK_DIR}/mpi-consumer")
  file(WRITE "${mpi_project}/CMakeLists.txt" [=[
cmake_minimum_required(VERSION 3.25)
project(hvsph_mpi_consumer CXX)
find_package(hvsph 0.1 REQUIRED COMPONENTS mpi)
get_target_property(linked hvsph::mpi INTERFACE_LINK_LIBRARIES)
if(NOT "MPI::MPI_CXX" IN_LIST linked OR NOT "hvsph::hvsph" IN_LIST linked)
  message(FATAL_ERROR "hvsph::mpi links ${linked}: expected hvsph::hvsph and MPI::MPI_CXX")
endif()
message(STATUS "hvsph::mpi links ${linked}")
]=])
  message(STATUS "Configuring a consumer of hvsph::mpi")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${mpi_project}" -B "${mpi_project}/build"
      "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    COMMAND_ERROR_IS_FATAL ANY)
endif()

message(STATUS "Configuring consumer (${MODE})")
execute_process(COMMAND "${CMAKE_COMMAND}" ${configure_args} COMMAND_ERROR_IS_FATAL ANY)

# What the consumer's configure found, from its cache.
load_cache("${build_dir}" READ_WITH_PREFIX consumer_ hvsph_DIR HVSPH_BUILD_TESTS
  HVSPH_BUILD_EXAMPLES HVSPH_BUILD_BENCHMARKS)
if(MODE STREQUAL "install")
  file(REAL_PATH "${prefix}" expected)
  file(REAL_PATH "${consumer_hvsph_DIR}" found)
  string(FIND "${found}/" "${expected}/" pos)
  if(NOT pos EQUAL 0)
    message(FATAL_ERROR "hvsph found in '${found}', expected under ${expected}")
  endif()
  message(STATUS "hvsph's package config found in ${found}")
else()
  foreach(option IN ITEMS HVSPH_BUILD_TESTS HVSPH_BUILD_EXAMPLES HVSPH_BUILD_BENCHMARKS)
    if(consumer_${option})
      message(FATAL_ERROR "hvsph as a subproject must not build its own tests/examples/benchmarks (${option} = ${consumer_${option}})")
    endif()
  endforeach()
endif()

message(STATUS "Building consumer (${MODE})")
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${build_dir}" --config "${BUILD_TYPE}"
                COMMAND_ERROR_IS_FATAL ANY)

find_program(consumer_exe sod_check
  PATHS "${build_dir}" "${build_dir}/${BUILD_TYPE}" NO_DEFAULT_PATH REQUIRED)
message(STATUS "Running ${consumer_exe}")
execute_process(COMMAND "${consumer_exe}" COMMAND_ERROR_IS_FATAL ANY)
