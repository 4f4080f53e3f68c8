# Benchmarks (Google Benchmark): one program per bench/<name>_bench.cc.
# Run them from build/bench/; their numbers are reported with the commit and the machine they
# were measured on, never asserted in tests.
file(GLOB GV2R_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${GV2R_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gv2r_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GV2R_SHARED_DATA_DIR="${GV2R_SHARED_DATA_DIR}")
  foreach(lib gv2r_hw gv2r_sim gv2r_exp)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
