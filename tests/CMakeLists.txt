find_package(doctest REQUIRED)

# doctest's main(), compiled once and shared by every test executable.
add_library(hvsph_doctest_main STATIC doctest_main.cpp)
target_link_libraries(hvsph_doctest_main PUBLIC doctest::doctest)
target_compile_features(hvsph_doctest_main PUBLIC cxx_std_20)
hvsph_target_warnings(hvsph_doctest_main)

# One CTest test per tests/test_*.cpp, labelled `unit` unless the source declares its own labels
# with a line such as
#   // ctest-labels: stability slow
# A build that will not run some labels (the ci-asan preset: acceptance, slow, consumer) lists
# them in HVSPH_SKIP_TEST_LABELS, and the tests that carry one are not compiled at all.
#
# The sources of one set of labels make one executable, tests/hvsph_tests_<labels> (for example
# hvsph_tests_unit_acceptance), compiled a few files to a translation unit (a unity build of
# HVSPH_TEST_UNITY_BATCH files: the headers, most of a small test's compile time, are read
# once a unit instead of once a file; each file's code sits in a namespace of its own,
# tests/unity_namespace.hpp). A file's CTest test runs that executable on the file's test cases
# alone (doctest's --source-file), and fails if it finds none.
set(HVSPH_SKIP_TEST_LABELS "" CACHE STRING
    "Test labels whose tests this build neither compiles nor registers (a ;-list)")
set(HVSPH_TEST_UNITY_BATCH 5 CACHE STRING
    "Test sources compiled together in one translation unit (1: each on its own)")
file(GLOB HVSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(SORT HVSPH_TEST_SOURCES)
set(hvsph_test_groups "")
foreach(source IN LISTS HVSPH_TEST_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  set(labels unit)
  file(STRINGS "${source}" label_lines REGEX "^[ \t]*//[ \t]*ctest-labels:")
  if(label_lines)
    set(labels "")
    foreach(line IN LISTS label_lines)
      string(REGEX REPLACE "^[ \t]*//[ \t]*ctest-labels:[ \t]*" "" line "${line}")
      string(STRIP "${line}" line)
      separate_arguments(line_labels UNIX_COMMAND "${line}")
      list(APPEND labels ${line_labels})
    endforeach()
    list(REMOVE_DUPLICATES labels)
    if(NOT labels)
      message(FATAL_ERROR "${source}: empty `// ctest-labels:` line")
    endif()
  endif()
  set(skipped OFF)
  foreach(label IN LISTS labels)
    if(label IN_LIST HVSPH_SKIP_TEST_LABELS)
      set(skipped ON)
    endif()
  endforeach()
  if(skipped)
    continue()
  endif()
  list(JOIN labels "_" group)
  if(NOT group IN_LIST hvsph_test_groups)
    list(APPEND hvsph_test_groups ${group})
  endif()
  list(APPEND hvsph_test_sources_${group} "${source}")
  set(executable hvsph_tests_${group})
  add_test(NAME ${name} COMMAND ${executable} "--source-file=*/${name}.cpp")
  # Passive OpenMP waits: under `ctest -j2` on two cores, spinning barriers of concurrent test
  # processes would slow each other by orders of magnitude; results do not depend on it.
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 600
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE"
                       FAIL_REGULAR_EXPRESSION "test cases: +0 [|]")
endforeach()
foreach(group IN LISTS hvsph_test_groups)
  set(executable hvsph_tests_${group})
  add_executable(${executable} ${hvsph_test_sources_${group}})
  target_link_libraries(${executable} PRIVATE hvsph::hvsph doctest::doctest hvsph_doctest_main
                                              hvsph_scheme_runs)
  set_target_properties(${executable} PROPERTIES UNITY_BUILD ON
                        UNITY_BUILD_BATCH_SIZE ${HVSPH_TEST_UNITY_BATCH}
                        UNITY_BUILD_UNIQUE_ID HVSPH_UNITY_ID)
  hvsph_target_warnings(${executable})
endforeach()

if(HVSPH_MPI)
  add_subdirectory(mpi)
endif()

# Checks of the source tree itself, as CMake scripts (a fraction of a second each):
# docs_citations: every citation of the physics notes resolves in docs/physics.md and nothing
# points outside the repository; umbrella_header: hvsph.hpp includes every public header.
# They check the sources, not the build: a build that skips the label `source` (ci-asan, since
# the ci preset of the same run checks them) does not register them.
if(NOT "source" IN_LIST HVSPH_SKIP_TEST_LABELS)
  add_test(NAME docs_citations
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.cmake)
  add_test(NAME umbrella_header
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella.cmake)
  set_tests_properties(docs_citations umbrella_header PROPERTIES LABELS "unit;source" TIMEOUT 60)
  # format_check: every C++ source is as clang-format makes it with the top-level .clang-format.
  find_program(HVSPH_CLANG_FORMAT_EXE NAMES clang-format clang-format-14)
  if(HVSPH_CLANG_FORMAT_EXE)
    add_test(NAME format_check
      COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DCLANG_FORMAT=${HVSPH_CLANG_FORMAT_EXE} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
    set_tests_properties(format_check PROPERTIES LABELS "unit;source" TIMEOUT 120)
  elseif(HVSPH_CLANG_TIDY)
    message(FATAL_ERROR "the ci preset's format_check needs clang-format (.ci/install-deps)")
  endif()
endif()

# ---------------------------------------------------------------------------
# clang-tidy (HVSPH_CLANG_TIDY, on in the `ci` preset): the top-level .clang-tidy over the
# library headers, through test translation units that together include every header
# (hvsph.hpp; the shock-tube scene and L1 error; detail/openmp.hpp; the Noh and Sedov
# scenes). Only diagnostics in include/hvsph/ count: HeaderFilterRegex in .clang-tidy keeps
# the headers, the `.hpp` line filter drops those in the test sources themselves. One test per unit, so `ctest -j2` runs two.
# These units stay out of the unity build: clang-tidy finds a file's flags by its own name in
# compile_commands.json.
# ---------------------------------------------------------------------------
if(HVSPH_CLANG_TIDY)
  if(NOT CMAKE_EXPORT_COMPILE_COMMANDS)
    message(FATAL_ERROR "HVSPH_CLANG_TIDY needs CMAKE_EXPORT_COMPILE_COMMANDS=ON")
  endif()
  find_program(HVSPH_CLANG_TIDY_EXE NAMES clang-tidy clang-tidy-14 REQUIRED)
  foreach(unit IN ITEMS test_axisymmetric test_stability_1d test_determinism
                        test_stability_noh_sedov)
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/${unit}.cpp
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    add_test(NAME clang_tidy_${unit}
      COMMAND ${HVSPH_CLANG_TIDY_EXE} -p ${PROJECT_BINARY_DIR} --quiet
        "--line-filter=[{\"name\":\".hpp\"}]" ${CMAKE_CURRENT_SOURCE_DIR}/${unit}.cpp)
    set_tests_properties(clang_tidy_${unit} PROPERTIES LABELS tidy TIMEOUT 600)
  endforeach()
endif()

# ---------------------------------------------------------------------------
# Consumer tests: the project of docs/consumer-example (docs/user-guide.md, "Using hvsph
# from your project") built against hvsph::hvsph (a) from an installed copy found by
# find_package, (b) via add_subdirectory; driven by run_consumer.cmake.
# ---------------------------------------------------------------------------
set(HVSPH_CONSUMER_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
if(NOT HVSPH_CONSUMER_BUILD_TYPE)
  set(HVSPH_CONSUMER_BUILD_TYPE Release)
endif()
set(hvsph_consumer_common_args
  -DCONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/docs/consumer-example
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
  -DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
  -DBUILD_TYPE=${HVSPH_CONSUMER_BUILD_TYPE}
  -DGENERATOR=${CMAKE_GENERATOR})

add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND}
    ${hvsph_consumer_common_args}
    -DMODE=install
    -DEXPECT_MPI=${HVSPH_MPI}
    -DHVSPH_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-install
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_COMMAND}
    ${hvsph_consumer_common_args}
    -DMODE=add_subdirectory
    -DHVSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-add-subdirectory
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_install consumer_add_subdirectory
  PROPERTIES LABELS "unit;consumer" TIMEOUT 600)
