# A minimal downstream project: checks that hvsph::hvsph is usable either from
# an installed package (find_package) or as a subproject (add_subdirectory).
cmake_minimum_required(VERSION 3.25)
project(hvsph_consumer CXX)

set(HVSPH_SOURCE_DIR "" CACHE PATH "If set, use hvsph from this source tree via add_subdirectory")
set(HVSPH_EXPECT_PREFIX "" CACHE PATH "If set, fail unless hvsph's package config is found under it")

if(HVSPH_SOURCE_DIR)
  add_subdirectory(${HVSPH_SOURCE_DIR} hvsph-build)
  if(HVSPH_BUILD_TESTS OR HVSPH_BUILD_EXAMPLES OR HVSPH_BUILD_BENCHMARKS OR TARGET hvsph_doctest_main)
    message(FATAL_ERROR "hvsph as a subproject must not build its own tests/examples/benchmarks")
  endif()
else()
  find_package(hvsph 0.1 REQUIRED)
  message(STATUS "hvsph ${hvsph_VERSION} found in ${hvsph_DIR}")
  if(HVSPH_EXPECT_PREFIX)
    file(REAL_PATH "${HVSPH_EXPECT_PREFIX}" expected)
    file(REAL_PATH "${hvsph_DIR}" found)
    string(FIND "${found}" "${expected}/" pos)
    if(NOT pos EQUAL 0)
      message(FATAL_ERROR "hvsph found in ${found}, expected under ${expected}")
    endif()
  endif()
endif()

if(NOT TARGET hvsph::hvsph)
  message(FATAL_ERROR "hvsph::hvsph is not defined")
endif()

add_executable(hvsph_consumer main.cpp)
target_link_libraries(hvsph_consumer PRIVATE hvsph::hvsph)
