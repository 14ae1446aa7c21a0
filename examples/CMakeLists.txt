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
# hvsph_run.cpp is the scene-file runner hvsph-run (below); it needs nlohmann-json.
find_package(nlohmann_json 3.10 QUIET)
if(NOT nlohmann_json_FOUND)
  message(STATUS "hvsph: nlohmann-json not found (Debian: nlohmann-json3-dev), not building hvsph-run")
  list(FILTER HVSPH_EXAMPLE_SOURCES EXCLUDE REGEX "/hvsph_run\\.cpp$")
endif()
foreach(source IN LISTS HVSPH_EXAMPLE_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  hvsph_add_example(${name})
endforeach()

# ---------------------------------------------------------------------------
# hvsph-run, the installed scene-file runner (docs/scene-files.md): the main program, the
# dispatch table and one translation unit of solver specialisations per geometry.
# ---------------------------------------------------------------------------
if(TARGET hvsph_run)
  target_sources(hvsph_run PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/runner/schemes.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/runner/schemes_1d.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/runner/schemes_rz.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/runner/schemes_3d.cpp)
  target_link_libraries(hvsph_run PRIVATE nlohmann_json::nlohmann_json)
  set_target_properties(hvsph_run PROPERTIES OUTPUT_NAME hvsph-run)
  # OPTIONAL: installing a tree in which hvsph-run was not built (only the library and tests, as
  # the consumer test does) installs the rest.
  install(TARGETS hvsph_run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} OPTIONAL)
endif()

# hvsph_add_bad_input_tests(<program> <check script> <output define> <entries>...): one CTest
# test <program>_cli_bad_<name> per entry "<name>:<text the message must hold>:<a|b|c>", run as
# `cmake -DMODE=bad -P <check script>`; <output define> (e.g. "-DOUTPUT=", or "" for none) names
# the output the run must not write, <build>/<program>_cli_bad_<name>. The tests' names go to <program>_bad_tests.
function(hvsph_add_bad_input_tests program script output_define)
  set(tests "")
  foreach(entry IN LISTS ARGN)
    string(REPLACE ":" ";" fields "${entry}")
    list(GET fields 0 name)
    list(GET fields 1 option)
    list(GET fields 2 args)
    set(output "")
    if(output_define)
      set(output "${output_define}${CMAKE_BINARY_DIR}/${program}_cli_bad_${name}")
    endif()
    add_test(NAME ${program}_cli_bad_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DMODE=bad "-DARGS=${args}"
        "-DOPTION=${option}" ${output} -P ${script})
    list(APPEND tests ${program}_cli_bad_${name})
  endforeach()
  set(${program}_bad_tests ${tests} PARENT_SCOPE)
endfunction()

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
    "x0_outside:--x0:--x0|2"
    "eta_0:--eta:--eta|0"
    "interaction_bogus:--interaction:--interaction|bogus"
    "integrator_rk4:--integrator must be ssp_rk2 or leapfrog, got 'rk4':--integrator|rk4")
  hvsph_add_bad_input_tests(shock_tube ${hvsph_cli_check} "-DOUTPUT=" ${hvsph_cli_bad})
  list(APPEND hvsph_cli_tests ${shock_tube_bad_tests})

  # An existing --output without --overwrite: exit 2, the file unchanged.
  add_test(NAME shock_tube_cli_existing_output
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shock_tube> -DMODE=existing
      "-DARGS=--case|sod|--particles|200"
      -DOUTPUT=${hvsph_cli_dir}/shock_tube_cli_existing.csv -P ${hvsph_cli_check})
  list(APPEND hvsph_cli_tests shock_tube_cli_existing_output)

  # A run that blows up (LeBlanc's tube at a Courant number of 50): exit 1, a message naming
  # step and particle, and the last good state in <output>.last_good.csv.
  add_test(NAME shock_tube_cli_fault
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shock_tube> -DMODE=fault
      "-DARGS=--case|leblanc|--particles|200|--cfl|50"
      -DOUTPUT=${hvsph_cli_dir}/shock_tube_cli_fault.csv -P ${hvsph_cli_check})
  list(APPEND hvsph_cli_tests shock_tube_cli_fault)

  # Passive OpenMP waits, as in the unit tests: ctest runs these side by side, and threads
  # spinning at the solver's many short parallel loops would slow each other down badly.
  set_tests_properties(${hvsph_cli_tests} PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# ---------------------------------------------------------------------------
# Command-line tests of the plate_impact example (label `cli`), driven by
# check_plate_impact_cli.cmake. Arguments are separated by '|'.
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET plate_impact)
  set(hvsph_plate_check ${CMAKE_CURRENT_SOURCE_DIR}/check_plate_impact_cli.cmake)

  add_test(NAME plate_impact_cli_good
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:plate_impact> -DMODE=good
      "-DARGS=--particles|200|--interaction|standard" -P ${hvsph_plate_check})
  add_test(NAME plate_impact_cli_json
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:plate_impact> -DMODE=json
      "-DARGS=--particles|200|--interaction|riemann" -P ${hvsph_plate_check})
  set(hvsph_plate_tests plate_impact_cli_good plate_impact_cli_json)

  # Bad inputs, each "<test name>:<option the message must name>:<arguments>": exit 2, a
  # message naming the option on stderr, nothing printed on stdout.
  set(hvsph_plate_bad
    "flyer_unknown:--flyer:--flyer|unobtainium"
    "target_unknown:--target:--target|bogus"
    "velocity_0:--velocity:--velocity|0"
    "velocity_negative:--velocity:--velocity|-1"
    "flyer_thickness_0:--flyer-thickness:--flyer-thickness|0"
    "target_thickness_negative:--target-thickness:--target-thickness|-4"
    "flyer_thinner_than_10_spacings:--flyer-thickness:--flyer-thickness|0.05"
    "particles_5:--particles:--particles|5"
    "t_end_0:--t-end:--t-end|0"
    "interaction_bogus:--interaction:--interaction|bogus")
  hvsph_add_bad_input_tests(plate_impact ${hvsph_plate_check} "" ${hvsph_plate_bad})
  list(APPEND hvsph_plate_tests ${plate_impact_bad_tests})

  # Passive OpenMP waits, as for the shock_tube tests above.
  set_tests_properties(${hvsph_plate_tests} PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# ---------------------------------------------------------------------------
# Command-line tests of the debris_cloud example (label `cli`): a short coarse run, the refusal
# to replace its outputs, and bad inputs (check_debris_cloud_cli.cmake).
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET debris_cloud)
  set(hvsph_debris_check ${CMAKE_CURRENT_SOURCE_DIR}/check_debris_cloud_cli.cmake)
  set(hvsph_debris_short "--spacing|0.8|--plate-thickness|1.6|--t-end|2|--snapshots|1")
  add_test(NAME debris_cloud_cli_good
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:debris_cloud> -DMODE=good
      "-DARGS=${hvsph_debris_short}" -DDIR=${CMAKE_BINARY_DIR}/debris_cli_good -P ${hvsph_debris_check})
  add_test(NAME debris_cloud_cli_3d
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:debris_cloud> -DMODE=good
      "-DARGS=${hvsph_debris_short}|--geometry|3d|--interaction|standard|--diameter|6.4"
      -DDIR=${CMAKE_BINARY_DIR}/debris_cli_3d -P ${hvsph_debris_check})
  add_test(NAME debris_cloud_cli_leapfrog
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:debris_cloud> -DMODE=good
      "-DARGS=${hvsph_debris_short}|--integrator|leapfrog"
      -DDIR=${CMAKE_BINARY_DIR}/debris_cli_leapfrog -P ${hvsph_debris_check})
  add_test(NAME debris_cloud_cli_existing
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:debris_cloud> -DMODE=existing
      "-DARGS=${hvsph_debris_short}" -DDIR=${CMAKE_BINARY_DIR}/debris_cli_existing
      -P ${hvsph_debris_check})
  # A run that blows up (60 km/s at a Courant number of 1000): exit 1, last_good.vtu written.
  add_test(NAME debris_cloud_cli_fault
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:debris_cloud> -DMODE=fault
      "-DARGS=${hvsph_debris_short}|--cfl|1000|--velocity|60"
      -DDIR=${CMAKE_BINARY_DIR}/debris_cli_fault -P ${hvsph_debris_check})
  set(hvsph_debris_tests debris_cloud_cli_good debris_cloud_cli_3d debris_cloud_cli_leapfrog
    debris_cloud_cli_existing debris_cloud_cli_fault)
  set(hvsph_debris_bad
    "case:unknown case:--case|4-9999"
    "geometry:--geometry:--geometry|2d"
    "interaction:--interaction:--interaction|bogus"
    "spacing:spacing:--spacing|0"
    "thin_plate:thickness must be >= spacing:--plate-thickness|0.1"
    "velocity:velocity:--velocity|-1"
    "t_end_0:t_end must be > 0, got 0:--t-end|0"
    "spacing_over_diameter:diameter must be >= spacing 12, got 9.6:--spacing|12"
    "projectile_cube:projectile must be sphere, cylinder, rod or disk, got cube:--projectile|cube"
    "snapshots:--snapshots:--snapshots|0"
    "cfl:--cfl:--cfl|0"
    "integrator:--integrator must be ssp_rk2 or leapfrog, got 'verlet':--integrator|verlet")
  hvsph_add_bad_input_tests(debris_cloud ${hvsph_debris_check} "-DDIR=" ${hvsph_debris_bad})
  list(APPEND hvsph_debris_tests ${debris_cloud_bad_tests})
  set_tests_properties(${hvsph_debris_tests} PROPERTIES LABELS cli TIMEOUT 300
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# ---------------------------------------------------------------------------
# Bad command lines of the studies (label `cli`): refused with exit 2 before any run, the
# message naming the option (check_bad_cli.cmake).
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET accuracy_cost AND TARGET tube_settings)
  set(hvsph_bad_check ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_cli.cmake)
  hvsph_add_bad_input_tests(accuracy_cost ${hvsph_bad_check} ""
    "max_particles_50:--max-particles:--max-particles|50"
    "cases_bogus:--cases:--cases|sod,bogus")
  hvsph_add_bad_input_tests(tube_settings ${hvsph_bad_check} ""
    "case_bogus:--case:--case|bogus")
  set_tests_properties(${accuracy_cost_bad_tests} ${tube_settings_bad_tests} PROPERTIES
    LABELS cli TIMEOUT 60 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# ---------------------------------------------------------------------------
# Tests of hvsph-run (label `cli`), driven by check_hvsph_run_cli.cmake: bad scene files, every
# seed scene at reduced resolution against its C++ example, restart, existing outputs, Sedov and
# Noh, and VTK opening every output (check_outputs_vtk.py).
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET hvsph_run)
  set(hvsph_run_check ${CMAKE_CURRENT_SOURCE_DIR}/check_hvsph_run_cli.cmake)
  set(hvsph_scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
  set(hvsph_bad_scenes ${CMAKE_CURRENT_SOURCE_DIR}/runner/bad-scenes)
  set(hvsph_run_out ${CMAKE_BINARY_DIR}/hvsph_run_cli)
  set(hvsph_run_tests "")

  add_test(NAME hvsph_run_cli_list_schemes COMMAND hvsph_run --list-schemes)
  set_tests_properties(hvsph_run_cli_list_schemes PROPERTIES PASS_REGULAR_EXPRESSION
    "1d standard-no-heat-flux ideal-gas: Solver<hvsph::Line, CubicBSpline, runner::StandardNoHeatFlux")
  list(APPEND hvsph_run_tests hvsph_run_cli_list_schemes)

  # Bad scene files, each "<file stem>;<text>|<text>...": exit 2, every text on stderr, no output.
  set(hvsph_run_bad
    "negative-c0@materials[1].c0: must be > 0, got -5"
    "unknown-key@bodies[0].radus: unknown key (expected one of: name, shape, z, velocity"
    "several@dimension: must be one of 1d, rz, 3d, got 2d|end_time: must be > 0, got 0|materials[1]: unknown library material 'unobtainium'|solver.courant: must be > 0, got -1|4 problems"
    "unknown-material@materials[0]: unknown library material 'unobtainium' (known: al2024-t4, al6061-t6, steel, copper, ideal-gas, monatomic-gas)"
    "thin-plate@bodies[1]: Plate: thickness must be >= spacing 0.2, got 0.1"
    "mixed-eos@materials[1].eos: every material of a scene must have the equation of state of materials[0] (mie-gruneisen), got ideal-gas"
    "late-output@output.times[0]: must be a time in (0, end_time 7.2"
    "uncompiled@interaction: the combination rz riemann-kc-bounded mie-gruneisen is not compiled into hvsph-run, which has:|rz riemann-bounded mie-gruneisen"
    "viscosity-on-riemann@interaction.viscosity: only the standard scheme has it (scheme is riemann)"
    "tube-x0-outside@setup.x0: must be inside the domain (-12, 12), got 20"
    "syntax@syntax.json:4:13: JSON syntax error: parse error at line 4, column 13"
    "missing@missing.json: cannot open the scene file"
    "overlap@bodies: add_body (Plate|must be outside the body (bodies must not overlap)"
    "integrator@solver.integrator: must be one of ssp_rk2, leapfrog, got rk4")
  foreach(entry IN LISTS hvsph_run_bad)
    string(FIND "${entry}" "@" at)
    string(SUBSTRING "${entry}" 0 ${at} name)
    math(EXPR after "${at} + 1")
    string(SUBSTRING "${entry}" ${after} -1 expect)
    add_test(NAME hvsph_run_cli_bad_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=bad
        -DSCENE=${hvsph_bad_scenes}/${name}.json -DDIR=${hvsph_run_out}/bad_${name}
        "-DEXPECT=${expect}" -P ${hvsph_run_check})
    list(APPEND hvsph_run_tests hvsph_run_cli_bad_${name})
  endforeach()

  # A known limit (docs/stability.md): a gas sphere expanding into vacuum in 3D stops with a
  # non-positive continuity density; the fault names it and the last good state is written.
  # Once the limit is mended, this check of the runner's fault path needs a run made to fail.
  add_test(NAME hvsph_run_cli_fault_gas_sphere_vacuum
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=fault
      -DSCENE=${hvsph_scenes}/gas-sphere-vacuum.json -DDIR=${hvsph_run_out}/fault_gas_sphere
      "-DEXPECT=non-positive or non-finite rho" -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_fault_gas_sphere_vacuum)

  # Bad options with a good scene, each "<name>@<arguments>@<text>".
  foreach(entry "restart_missing@--restart|/nonexistent/checkpoint_0000.ckp@--restart: '/nonexistent/checkpoint_0000.ckp' does not exist"
      "coarsen_0@--coarsen|0@--coarsen: must be > 0, got 0"
      "end_time_negative@--end-time|-1@--end-time: must be > 0, got -1"
      "threads_0@--threads|0@--threads: must be >= 1, got 0")
    string(REPLACE "@" ";" fields "${entry}")
    list(GET fields 0 name)
    list(GET fields 1 arguments)
    list(GET fields 2 expect)
    add_test(NAME hvsph_run_cli_bad_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=bad
        -DSCENE=${hvsph_scenes}/debris-4-1289.json -DDIR=${hvsph_run_out}/bad_${name}
        "-DARGS=${arguments}" "-DEXPECT=${expect}" -P ${hvsph_run_check})
    list(APPEND hvsph_run_tests hvsph_run_cli_bad_${name})
  endforeach()

  # Every debris cloud of debris_cloud_cases() against the debris_cloud example at the same
  # coarse spacing and short end time: the same cloud velocities to the last digit. Entries
  # "<case>:<coarsen>:<spacing>:<snapshots>" (spacing = 0.2 coarsen, exact in binary).
  if(TARGET debris_cloud)
    foreach(entry formation:2:0.4:9 4-1289:2:0.4:5 4-1291:2:0.4:5 4-1353:2:0.4:5 v3:2:0.4:5
        v8:2:0.4:5 v10:2:0.4:5 sphere:2:0.4:5 cylinder:2:0.4:5 rod:2:0.4:5 disk:2:0.4:5)
      string(REPLACE ":" ";" fields "${entry}")
      list(GET fields 0 case)
      list(GET fields 1 coarsen)
      list(GET fields 2 spacing)
      list(GET fields 3 snapshots)
      add_test(NAME hvsph_run_cli_debris_${case}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=debris
          -DSCENE=${hvsph_scenes}/debris-${case}.json -DDIR=${hvsph_run_out}/debris_${case}
          "-DARGS=--coarsen|${coarsen}|--end-time|1.5"
          -DEXAMPLE=$<TARGET_FILE:debris_cloud>
          "-DEXAMPLE_ARGS=--case|${case}|--spacing|${spacing}|--t-end|1.5|--snapshots|${snapshots}"
          -P ${hvsph_run_check})
      list(APPEND hvsph_run_tests hvsph_run_cli_debris_${case})
    endforeach()
  endif()

  # The seed shock tubes against the shock_tube example at a tenth of their particles.
  if(TARGET shock_tube)
    foreach(entry seed:320 seed-kbar:160)
      string(REPLACE ":" ";" fields "${entry}")
      list(GET fields 0 case)
      list(GET fields 1 particles)
      add_test(NAME hvsph_run_cli_tube_${case}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=tube
          -DSCENE=${hvsph_scenes}/shock-tube-${case}.json -DDIR=${hvsph_run_out}/tube_${case}
          "-DARGS=--coarsen|10"
          -DEXAMPLE=$<TARGET_FILE:shock_tube>
          "-DEXAMPLE_ARGS=--case|${case}|--particles|${particles}|--interaction|riemann"
          -P ${hvsph_run_check})
      list(APPEND hvsph_run_tests hvsph_run_cli_tube_${case})
    endforeach()
  endif()

  # A run with a checkpoint inside the cloud-sampling window, continued from it: bit for bit.
  add_test(NAME hvsph_run_cli_restart
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=restart
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/runner/test-scenes/restart.json
      -DDIR=${hvsph_run_out}/restart -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  add_test(NAME hvsph_run_cli_restart_leapfrog
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=restart
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/runner/test-scenes/restart-leapfrog.json
      -DDIR=${hvsph_run_out}/restart_leapfrog -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  add_test(NAME hvsph_run_cli_existing
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=existing
      -DSCENE=${hvsph_scenes}/debris-4-1289.json -DDIR=${hvsph_run_out}/existing
      "-DARGS=--coarsen|4|--end-time|0.5" -P ${hvsph_run_check})
  # The same run on 1 and on 2 OpenMP threads: the same final snapshot, byte for byte.
  add_test(NAME hvsph_run_cli_threads
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=threads
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/runner/test-scenes/restart.json
      -DDIR=${hvsph_run_out}/threads -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_restart hvsph_run_cli_restart_leapfrog
    hvsph_run_cli_existing hvsph_run_cli_threads)

  # Sedov and Noh at coarse resolution and short end times.
  # Entries "<scene>:<key>:<coarsen>:<end time>:<scheme>".
  foreach(entry "sedov-rz:sedov:4:0.02:rz standard ideal-gas"
      "sedov-3d:sedov:3:0.01:3d standard ideal-gas" "noh-rz:noh:2:0.1:rz standard ideal-gas"
      "noh-3d:noh:2:0.1:3d standard ideal-gas" "noh-1d:noh:4:0.2:1d standard ideal-gas")
    string(REPLACE ":" ";" fields "${entry}")
    list(GET fields 0 scene)
    list(GET fields 1 key)
    list(GET fields 2 coarsen)
    list(GET fields 3 end)
    list(GET fields 4 scheme)
    add_test(NAME hvsph_run_cli_${scene}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=setup -DKEY=${key}
        "-DSCHEME=${scheme}"
        -DSCENE=${hvsph_scenes}/${scene}.json -DDIR=${hvsph_run_out}/${scene}
        "-DARGS=--coarsen|${coarsen}|--end-time|${end}" -P ${hvsph_run_check})
    list(APPEND hvsph_run_tests hvsph_run_cli_${scene})
  endforeach()
  # A scene that asks for no heat flux runs Standard<MonaghanViscosity, NoHeatFlux>.
  add_test(NAME hvsph_run_cli_sedov-rz-no-heat-flux
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=setup -DKEY=sedov
      "-DSCHEME=rz standard-no-heat-flux ideal-gas"
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/runner/test-scenes/sedov-rz-no-heat-flux.json
      -DDIR=${hvsph_run_out}/sedov-rz-no-heat-flux "-DARGS=--coarsen|4|--end-time|0.02"
      -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_sedov-rz-no-heat-flux)

  # VTK (python3-vtk9) opens every output file of runs that wrote .vtu, .pvd, .csv and .json;
  # skipped only when `import vtk` fails. Debian's python3 is the one with python3-vtk9.
  find_program(HVSPH_PYTHON3 NAMES python3 HINTS /usr/bin)
  if(HVSPH_PYTHON3)
    add_test(NAME hvsph_run_cli_vtk
      COMMAND ${HVSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs_vtk.py
        ${hvsph_run_out}/restart ${hvsph_run_out}/tube_seed ${hvsph_run_out}/noh-3d)
    # The runs whose outputs it reads are its fixtures: `ctest -R vtk` runs them first.
    set_tests_properties(hvsph_run_cli_restart hvsph_run_cli_tube_seed hvsph_run_cli_noh-3d
      PROPERTIES FIXTURES_SETUP hvsph_run_outputs)
    set_tests_properties(hvsph_run_cli_vtk PROPERTIES SKIP_RETURN_CODE 77
      FIXTURES_REQUIRED hvsph_run_outputs)
    list(APPEND hvsph_run_tests hvsph_run_cli_vtk)
  endif()

  set_tests_properties(${hvsph_run_tests} PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# ---------------------------------------------------------------------------
# The examples the docs show (label `cli`), their printed numbers checked by
# check_doc_examples.cmake: readme_example (README.md), custom_eos and custom_interaction
# (docs/architecture.md).
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET readme_example AND TARGET custom_eos AND TARGET custom_interaction)
  foreach(example readme_example custom_eos custom_interaction)
    string(REPLACE "_example" "" mode ${example})
    add_test(NAME ${example}_cli
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${example}> -DMODE=${mode}
        -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/${example}.cpp -DREADME=${PROJECT_SOURCE_DIR}/README.md
        -DDOC=${PROJECT_SOURCE_DIR}/docs/architecture.md
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_examples.cmake)
  endforeach()
  set_tests_properties(readme_example_cli custom_eos_cli custom_interaction_cli PROPERTIES
    LABELS cli TIMEOUT 120 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMP_NUM_THREADS=1")
endif()
