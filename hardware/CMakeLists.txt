# gv2r_hw: the backend-neutral hardware interface and the real backends.
# Nothing in the interface mentions MuJoCo or a vendor SDK.
file(GLOB GV2R_HW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/realman/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/replay/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/fake/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/execution/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/netcam/*.cpp)
add_library(gv2r_hw STATIC ${GV2R_HW_SOURCES})
target_link_libraries(gv2r_hw PUBLIC gv2r_core)

if(GV2R_WITH_REALSENSE)
  find_package(realsense2 REQUIRED)
  file(GLOB GV2R_RS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/realsense/*.cpp)
  target_sources(gv2r_hw PRIVATE ${GV2R_RS_SOURCES})
  target_link_libraries(gv2r_hw PUBLIC realsense2::realsense2)
  target_compile_definitions(gv2r_hw PUBLIC GV2R_WITH_REALSENSE=1)
endif()
