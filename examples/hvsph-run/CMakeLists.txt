# hvsph-run, the installed scene-file runner (docs/scene-files.md), and its tests. Added from
# examples/CMakeLists.txt (hvsph_add_example; the tests compare with the debris_cloud and
# shock_tube examples). The scenes it documents are in examples/scenes/, its own test data here:
# bad-scenes/ (refused scene files) and test-scenes/.

# The scene format is JSON, read with nlohmann-json (Debian: nlohmann-json3-dev, which
# .ci/install-deps installs): required with the examples, so that hvsph-run is always built and
# installed with them.
find_package(nlohmann_json 3.10 REQUIRED)

# The main program, the dispatch table and one translation unit of the runner's specialisations
# per geometry; the solvers themselves are hvsph_run_solvers' (examples/scheme-runs/), which the
# tests and the other programs share.
hvsph_add_example(hvsph_run)
target_sources(hvsph_run PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/schemes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/schemes_1d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/schemes_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/schemes_rz.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/schemes_3d.cpp)
target_link_libraries(hvsph_run PRIVATE nlohmann_json::nlohmann_json hvsph_run_solvers)
# With HVSPH_MPI it runs RZ and 3D scenes under mpirun (run.hpp, RunSolver), on one rank with the
# bits of a build without it.
if(HVSPH_MPI)
  target_link_libraries(hvsph_run PRIVATE hvsph::mpi)
  target_compile_definitions(hvsph_run PRIVATE HVSPH_EXAMPLES_MPI)
endif()
set_target_properties(hvsph_run PROPERTIES OUTPUT_NAME hvsph-run)
install(TARGETS hvsph_run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---------------------------------------------------------------------------
# Tests of hvsph-run (label `cli`), driven by check_hvsph_run_cli.cmake: bad scene files, every
# seed scene at reduced resolution against its C++ example, restart, existing outputs, Sedov and
# Noh, and VTK opening every output (check_outputs_vtk.py).
# ---------------------------------------------------------------------------
if(HVSPH_BUILD_TESTS AND TARGET hvsph_run)
  set(hvsph_run_check ${CMAKE_CURRENT_SOURCE_DIR}/check_hvsph_run_cli.cmake)
  set(hvsph_scenes ${CMAKE_CURRENT_SOURCE_DIR}/../scenes)
  set(hvsph_bad_scenes ${CMAKE_CURRENT_SOURCE_DIR}/bad-scenes)
  set(hvsph_run_out ${CMAKE_BINARY_DIR}/hvsph_run_cli)
  set(hvsph_run_tests "")

  add_test(NAME hvsph_run_cli_list_schemes COMMAND hvsph_run --list-schemes)
  set_tests_properties(hvsph_run_cli_list_schemes PROPERTIES PASS_REGULAR_EXPRESSION
    "1d standard-no-heat-flux ideal-gas: Solver<hvsph::Line, CubicBSpline, hvsph::StandardNoHeatFlux")
  list(APPEND hvsph_run_tests hvsph_run_cli_list_schemes)
  add_test(NAME hvsph_run_cli_version COMMAND hvsph_run --version)
  set_tests_properties(hvsph_run_cli_version PROPERTIES PASS_REGULAR_EXPRESSION
    "^hvsph-run \\(hvsph ${PROJECT_VERSION}\\)")
  list(APPEND hvsph_run_tests hvsph_run_cli_version)

  # Bad scene files, each "<file stem>;<text>|<text>...": exit 2, every text on stderr, no output.
  set(hvsph_run_bad
    "negative-c0@materials[1].c0: must be > 0, got -5"
    "unknown-key@bodies[0].radus: unknown key (expected one of: name, shape, z, velocity"
    "several@dimension: must be one of 1d, 2d, rz, 3d, got 4d|end_time: must be > 0, got 0|materials[1]: unknown library material 'unobtainium'|solver.courant: must be > 0, got -1|4 problems"
    "unknown-material@materials[0]: unknown library material 'unobtainium' (known: al2024-t4, al6061-t6, steel, copper, ideal-gas, monatomic-gas)"
    "thin-plate@bodies[1]: Plate: thickness must be >= spacing 0.2, got 0.1"
    "mixed-eos@materials[1].eos: every material of a scene must have the equation of state of materials[0] (mie-gruneisen), got ideal-gas"
    "late-output@output.times[0]: must be a time in (0, end_time 7.2"
    "uncompiled@interaction.scheme: the combination rz riemann-kc-nc mie-gruneisen is not compiled into hvsph-run; for rz mie-gruneisen hvsph-run has standard, riemann-nc, riemann2-nc, riemann-hybrid-nc: set interaction.scheme to one of them"
    "uncompiled-acoustic@the combination rz riemann2 mie-gruneisen is not compiled|(or set interaction.contact_pressure to \"bounded\": riemann2-nc)"
    "scheme-variant-twice@interaction.contact_pressure: the scheme riemann-nc sets it (leave it out, or name the scheme riemann)"
    "scheme-unknown@interaction.scheme: must be one of standard, standard-no-heat-flux, riemann, riemann-kc, riemann2, riemann2-kc, riemann-nc, riemann-kc-nc, riemann2-nc, riemann-sum, riemann2-sum, riemann2s-sum, riemann-hf-sum, riemann2-hf-sum, riemann-hllc-sum, riemann-exact-sum, riemann-hybrid-nc, riemann-hybrid-cd, got riemann-acoustic"
    "viscosity-on-riemann@interaction.viscosity: only the standard scheme has it (scheme is riemann)"
    "tube-x0-outside@setup.x0: must be inside the domain (-12, 12), got 20"
    "syntax@syntax.json:4:13: JSON syntax error: parse error at line 4, column 13"
    "missing@missing.json: cannot open the scene file"
    "overlap@bodies: bodies[1] 'plate' overlaps bodies[0] 'projectile' (bodies must not overlap): bodies[0] 'projectile' has a particle at (z, r) = (0.1, 0.1), inside bodies[1] 'plate'"
    "misspelled@bodies[1].spacng: unknown key (did you mean 'spacing'?)|got riemann-hybird-nc (did you mean 'riemann-hybrid-nc'?)"
    "integrator@solver.integrator: must be one of ssp_rk2, leapfrog, ssp_rk3, got rk4"
    "strength@materials[0].yield_stress: must be > 0, got -1|materials[1].poisson_ratio: must be in (-1, 0.5), got 0.7|materials[2].strength: an ideal gas has no strength|materials[3].strength: must be one of none, von-mises, steinberg-guinan, got johnson-cook"
    "strength-steinberg-guinan@materials[0].yield_stress: is von-mises's|materials[1].strength: steinberg-guinan needs a library material")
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

  # --dry-run on the 3D Sedov scene, coarsened (its extent grown to hold the blast, and said
  # so): the estimates, and nothing written.
  add_test(NAME hvsph_run_cli_dry_run
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=dry
      -DSCENE=${hvsph_scenes}/sedov-3d.json -DDIR=${hvsph_run_out}/dry_run "-DARGS=--coarsen|2"
      "-DEXPECT=--coarsen 2: setup.extent grown from 0.6 to" -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_dry_run)
  # A solid with "scheme": "riemann" and no contact_pressure runs riemann-nc, the variant
  # compiled for solids (the key's default for them).
  add_test(NAME hvsph_run_cli_solid_riemann_default
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=dry
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/solid-riemann-default.json
      -DDIR=${hvsph_run_out}/solid_riemann_default "-DARGS=--coarsen|4"
      "-DEXPECT=with Solver<hvsph::Axisymmetric, CubicBSpline, hvsph::RiemannNoCohesion, hvsph::MieGruneisen>"
      -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_solid_riemann_default)
  # --coarsen 8 on 4-1289: the 0.8 mm plate keeps one spacing across (capped, and said so).
  add_test(NAME hvsph_run_cli_coarsen_capped
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=dry
      -DSCENE=${hvsph_scenes}/debris-4-1289.json -DDIR=${hvsph_run_out}/coarsen_capped
      "-DARGS=--coarsen|8"
      "-DEXPECT=--coarsen 8: bodies.1..spacing capped at 0.8, the body's smallest size, instead of 1.6"
      -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_coarsen_capped)
  # Every shipped scene takes --coarsen 4 (a dry run: built, three steps, nothing written).
  file(GLOB hvsph_shipped_scenes CONFIGURE_DEPENDS ${hvsph_scenes}/*.json)
  foreach(scene IN LISTS hvsph_shipped_scenes)
    get_filename_component(stem ${scene} NAME_WE)
    add_test(NAME hvsph_run_cli_coarsen_4_${stem}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=dry -DSCENE=${scene}
        -DDIR=${hvsph_run_out}/coarsen_4_${stem} "-DARGS=--coarsen|4" -P ${hvsph_run_check})
    list(APPEND hvsph_run_tests hvsph_run_cli_coarsen_4_${stem})
  endforeach()
  # A directory given as the scene.
  add_test(NAME hvsph_run_cli_bad_directory
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=bad
      -DSCENE=${hvsph_scenes} -DDIR=${hvsph_run_out}/bad_directory
      "-DEXPECT=${hvsph_scenes}: is a directory, not a scene file" -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_bad_directory)
  # A Courant number above 1 runs (a run may be made to fail) but is never silent.
  add_test(NAME hvsph_run_cli_courant_warning
    COMMAND hvsph_run ${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/courant-above-1.json --quiet
      --coarsen 10 --end-time 0.05 --overwrite --output-dir ${hvsph_run_out}/courant_warning)
  set_tests_properties(hvsph_run_cli_courant_warning PROPERTIES PASS_REGULAR_EXPRESSION
    "warning: solver.courant 1.5 is above 1")
  list(APPEND hvsph_run_tests hvsph_run_cli_courant_warning)

  # Bad options with a good scene, each "<name>@<arguments>@<text>".
  foreach(entry "restart_missing@--restart|/nonexistent/checkpoint_0000.ckp@--restart: '/nonexistent/checkpoint_0000.ckp' does not exist"
      "coarsen_0@--coarsen|0@--coarsen: must be > 0, got 0"
      "end_time_negative@--end-time|-1@--end-time: must be > 0, got -1"
      "threads_0@--threads|0@--threads: must be >= 1, got 0"
      "restart_sidecar@--restart|${CMAKE_CURRENT_SOURCE_DIR}/bad-restart/checkpoint_0000.ckp@checkpoint_0000.ckp.json' (the runner state beside the checkpoint): parse error at line 2")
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
          "-DEXAMPLE_ARGS=--case|${case}|--interaction|riemann-nc|--spacing|${spacing}|--t-end|1.5|--snapshots|${snapshots}"
          -P ${hvsph_run_check})
      list(APPEND hvsph_run_tests hvsph_run_cli_debris_${case})
    endforeach()
  endif()

  # A library name with its variant in it ("scheme": "riemann-nc") runs what debris_cloud
  # --interaction riemann-nc runs: the same cloud velocities to the last digit.
  if(TARGET debris_cloud)
    add_test(NAME hvsph_run_cli_scheme_name
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=debris
        -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/scheme-name.json
        -DDIR=${hvsph_run_out}/scheme_name "-DARGS=--coarsen|2|--end-time|1.5"
        -DEXAMPLE=$<TARGET_FILE:debris_cloud>
        "-DEXAMPLE_ARGS=--case|4-1289|--interaction|riemann-nc|--spacing|0.4|--t-end|1.5|--snapshots|5"
        -P ${hvsph_run_check})
    list(APPEND hvsph_run_tests hvsph_run_cli_scheme_name)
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

  # A run with a checkpoint inside the cloud-sampling window, continued from it: bit for bit;
  # and interrupted halfway (Ctrl-C's path), continued in place as it says: bit for bit.
  add_test(NAME hvsph_run_cli_restart
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=restart -DINTERRUPT=ON
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/restart.json
      -DDIR=${hvsph_run_out}/restart -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  add_test(NAME hvsph_run_cli_restart_leapfrog
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=restart
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/restart-leapfrog.json
      -DDIR=${hvsph_run_out}/restart_leapfrog -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  add_test(NAME hvsph_run_cli_existing
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=existing
      -DSCENE=${hvsph_scenes}/debris-4-1289.json -DDIR=${hvsph_run_out}/existing
      "-DARGS=--coarsen|4|--end-time|0.5" -P ${hvsph_run_check})
  # The same run on 1 and on 2 OpenMP threads: the same final snapshot, byte for byte.
  add_test(NAME hvsph_run_cli_threads
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=threads
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/restart.json
      -DDIR=${hvsph_run_out}/threads -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  # Solids with strength from the scene file (von Mises), with the leapfrog: continued from a
  # checkpoint, bit for bit (the deviator and its rate are checkpointed fields).
  add_test(NAME hvsph_run_cli_strength
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=restart
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/strength-rz.json
      -DDIR=${hvsph_run_out}/strength -DFINAL=snapshot_0004.vtu -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_restart hvsph_run_cli_restart_leapfrog
    hvsph_run_cli_existing hvsph_run_cli_threads hvsph_run_cli_strength)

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
  # The 1d plate impact of two slabs (examples/plate_impact.cpp's set-up) at half its
  # resolution: the summary's plateau pressure within 1 % of the exact impact (issue 18's goal);
  # and a 2d planar debris cloud, coarsened and short: the bodies built on the square lattice,
  # the mass kept.
  add_test(NAME hvsph_run_cli_plate-impact-1d
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=setup
      -DKEY=plate_impact -DERROR_KEY=plateau_pressure_relative_error -DTOLERANCE=0.01
      "-DSCHEME=1d riemann-hybrid-cd mie-gruneisen"
      -DSCENE=${hvsph_scenes}/plate-impact-1d.json -DDIR=${hvsph_run_out}/plate-impact-1d
      "-DARGS=--coarsen|2" -P ${hvsph_run_check})
  add_test(NAME hvsph_run_cli_debris-2d
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=setup -DKEY=impact
      "-DSCHEME=2d riemann-hybrid-nc mie-gruneisen"
      -DSCENE=${hvsph_scenes}/debris-2d.json -DDIR=${hvsph_run_out}/debris-2d
      "-DARGS=--coarsen|2|--end-time|1.5" -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_plate-impact-1d hvsph_run_cli_debris-2d)
  # A scene that asks for no heat flux runs Standard<MonaghanViscosity, NoHeatFlux>.
  add_test(NAME hvsph_run_cli_sedov-rz-no-heat-flux
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=setup -DKEY=sedov
      "-DSCHEME=rz standard-no-heat-flux ideal-gas"
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/sedov-rz-no-heat-flux.json
      -DDIR=${hvsph_run_out}/sedov-rz-no-heat-flux "-DARGS=--coarsen|4|--end-time|0.02"
      -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_sedov-rz-no-heat-flux)
  # Sedov in RZ with riemann-sum, to its end time at spacing 0.02 (1800 rings, about 2 s): the
  # summary's measured shock radius within 3 % of the exact one (measured: +1.7 %).
  add_test(NAME hvsph_run_cli_sedov-rz-riemann-sum
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=setup -DKEY=sedov
      "-DSCHEME=rz riemann-sum ideal-gas"
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/sedov-rz-riemann-sum.json
      -DDIR=${hvsph_run_out}/sedov-rz-riemann-sum "-DARGS=--coarsen|2"
      -DERROR_KEY=shock_radius_relative_error -DTOLERANCE=0.03 -P ${hvsph_run_check})
  list(APPEND hvsph_run_tests hvsph_run_cli_sedov-rz-riemann-sum)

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

  # With HVSPH_MPI: the restart scene on one process and on 2 ranks (its velocities within
  # round-off: the fastest mode sums in another order on 2 ranks), its 2-rank checkpoint
  # continued on one process, interrupted on 2 ranks, a solid with strength on 2 ranks against one
  # process, the gas sphere's fault on 2 ranks, and a 1d scene refused on 2 ranks.
  if(HVSPH_MPI AND HVSPH_PYTHON3)
    add_test(NAME hvsph_run_cli_mpi
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hvsph_run> -DMODE=mpi
        -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DPYTHON=${HVSPH_PYTHON3} -DTOLERANCE=1e-10
        -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/restart.json
        -DSCENE_1D=${hvsph_scenes}/shock-tube-seed.json
        -DSCENE_STRENGTH=${CMAKE_CURRENT_SOURCE_DIR}/test-scenes/strength-rz.json
        -DSCENE_FAULT=${hvsph_scenes}/gas-sphere-vacuum.json
        -DDIR=${hvsph_run_out}/mpi -P ${hvsph_run_check})
    set_tests_properties(hvsph_run_cli_mpi PROPERTIES LABELS "cli;mpi" TIMEOUT 300
      ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endif()
  # The scene of docs/scene-files.md's "Example", as a newcomer copies it out; with the
  # interrupted restart and the dry run, the rest of the `newcomer` label.
  add_test(NAME newcomer_doc_scene
    COMMAND ${CMAKE_COMMAND} -DMODE=scene -DPROGRAM=$<TARGET_FILE:hvsph_run>
      -DDOC=${PROJECT_SOURCE_DIR}/docs/scene-files.md -DDIR=${hvsph_run_out}/newcomer_scene
      -P ${PROJECT_SOURCE_DIR}/examples/check_newcomer.cmake)
  set_tests_properties(newcomer_doc_scene PROPERTIES TIMEOUT 120
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  set_tests_properties(newcomer_doc_scene hvsph_run_cli_restart hvsph_run_cli_dry_run PROPERTIES
    LABELS "cli;newcomer")
  # Two threads that stay two beside ctest's other tests (a fixed team, threads.hpp).
  set_tests_properties(hvsph_run_cli_threads PROPERTIES
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMP_DYNAMIC=false")
endif()
