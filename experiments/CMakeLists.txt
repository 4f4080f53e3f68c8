# gv2r_exp: experiment definitions, the parallel trial runner, shard merging and the paper's
# tables. The trial itself (a method run in the twin) is a pluggable function registered by
# name (experiments/method_registry.hpp).
# The reproduced-style baselines (experiments/baselines/) and the trial report
# (experiments/report/) are part of the same library.
file(GLOB GV2R_EXP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_library(gv2r_exp STATIC ${GV2R_EXP_SOURCES})
target_link_libraries(gv2r_exp PUBLIC gv2r_core Threads::Threads)
foreach(lib gv2r_sim gv2r_hw)
  if(TARGET ${lib})
    target_link_libraries(gv2r_exp PUBLIC ${lib})
  endif()
endforeach()
