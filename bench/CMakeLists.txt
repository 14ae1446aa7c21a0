find_package(benchmark REQUIRED)

# Every bench/bench_*.cpp is one Google Benchmark executable in <build>/bench (none is fine).
file(GLOB HVSPH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(SORT HVSPH_BENCH_SOURCES)
foreach(source IN LISTS HVSPH_BENCH_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE hvsph::hvsph benchmark::benchmark_main hvsph_scheme_runs)
  hvsph_target_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
# The memory benchmark's heap high-water mark (bench/heap_counter.hpp).
foreach(target IN ITEMS bench_pair_loops bench_skin_lists)
  if(TARGET ${target})
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/heap_counter.cpp)
  endif()
endforeach()
# The pair pass across lanes against one pair at a time (bench/bench_lane_pass.cpp): both with the
# flags of HVSPH_VECTOR_PAIRS, whatever the option, so that the two rows of a pair differ in the
# pass alone.
if(TARGET bench_lane_pass AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(bench_lane_pass PRIVATE -fno-math-errno -fno-trapping-math)
endif()
# The hvsph half of bench/sphexa-side-by-side.sh (issue 21, item 5), built with the benchmarks
# so that CI compiles it (its two solvers are among hvsph_scheme_runs'); no test runs it.
add_executable(sedov_side_by_side ${CMAKE_CURRENT_SOURCE_DIR}/sedov_side_by_side.cpp)
target_link_libraries(sedov_side_by_side PRIVATE hvsph::hvsph hvsph_scheme_runs)
hvsph_target_warnings(sedov_side_by_side)
set_target_properties(sedov_side_by_side PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The MPI domain's cost across ranks (HVSPH_MPI): bench/mpi-scaling.sh runs it.
if(HVSPH_MPI)
  add_executable(mpi_scaling ${CMAKE_CURRENT_SOURCE_DIR}/mpi_scaling.cpp)
  target_link_libraries(mpi_scaling PRIVATE hvsph::mpi)
  hvsph_target_warnings(mpi_scaling)
  set_target_properties(mpi_scaling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
