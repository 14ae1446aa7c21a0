find_package(CLI11 REQUIRED)

# hvsph_add_example(<name>): builds examples/<name>.cpp into <build>/examples/<name>.
function(hvsph_add_example name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE hvsph::hvsph CLI11::CLI11)
  hvsph_target_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
endfunction()

# Every examples/*.cpp is one example (none is fine).
file(GLOB HVSPH_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT HVSPH_EXAMPLE_SOURCES)
foreach(source IN LISTS HVSPH_EXAMPLE_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  hvsph_add_example(${name})
endforeach()

# ---------------------------------------------------------------------------
# Command-line tests of the shock_tube example (label `cli`), driven by
# check_shock_tube_cli.cmake. Arguments are separated by '|'.
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET shock_tube)
  set(hvsph_cli_check ${CMAKE_CURRENT_SOURCE_DIR}/check_shock_tube_cli.cmake)
  set(hvsph_cli_dir ${CMAKE_BINARY_DIR})

  add_test(NAME shock_tube_cli_good
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shock_tube> -DMODE=good
      "-DARGS=--case|sod|--particles|200|--interaction|riemann"
      -DOUTPUT=${hvsph_cli_dir}/sod_cli.csv -P ${hvsph_cli_check})
  add_test(NAME shock_tube_cli_json
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shock_tube> -DMODE=json
      "-DARGS=--case|sod|--particles|200|--interaction|riemann2"
      -DOUTPUT=${hvsph_cli_dir}/sod_cli_json.csv -P ${hvsph_cli_check})
  set(hvsph_cli_tests shock_tube_cli_good shock_tube_cli_json)

  # Bad inputs, each "<test name>:<option the message must name>:<arguments>": exit 2, a
  # message naming the option on stderr, no output file.
  set(hvsph_cli_bad
    "case_foo:--case:--case|foo"
    "left_density:--left:--left|-1,0,1"
    "gamma_1:--gamma:--gamma|1"
    "particles_5:--particles:--particles|5"
    "t_end_0:--t-end:--t-end|0"
    "t_end_abc:--t-end:--t-end|abc"
    "domain_reversed:--domain:--domain|1,0"
    "interaction_bogus:--interaction:--interaction|bogus")
  foreach(entry IN LISTS hvsph_cli_bad)
    string(REPLACE ":" ";" fields "${entry}")
    list(GET fields 0 name)
    list(GET fields 1 option)
    list(GET fields 2 args)
    add_test(NAME shock_tube_cli_bad_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shock_tube> -DMODE=bad
        "-DARGS=${args}" -DOPTION=${option}
        -DOUTPUT=${hvsph_cli_dir}/shock_tube_cli_bad_${name}.csv -P ${hvsph_cli_check})
    list(APPEND hvsph_cli_tests shock_tube_cli_bad_${name})
  endforeach()

  # An existing --output without --overwrite: exit 2, the file unchanged.
  add_test(NAME shock_tube_cli_existing_output
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shock_tube> -DMODE=existing
      "-DARGS=--case|sod|--particles|200"
      -DOUTPUT=${hvsph_cli_dir}/shock_tube_cli_existing.csv -P ${hvsph_cli_check})
  list(APPEND hvsph_cli_tests shock_tube_cli_existing_output)

  # Passive OpenMP waits, as in the unit tests: ctest runs these side by side, and threads
  # spinning at the solver's many short parallel loops would slow each other down badly.
  set_tests_properties(${hvsph_cli_tests} PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
