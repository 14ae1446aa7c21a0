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
