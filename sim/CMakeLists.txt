# gv2r_sim: the MuJoCo digital twin (model built from assets/rm75/rm75.urdf, OSMesa RGB-D
# rendering, four task scenes with physical success checks, the hardware interface on the twin).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

file(GLOB_RECURSE GV2R_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gv2r_sim STATIC ${GV2R_SIM_SOURCES})
target_include_directories(gv2r_sim PUBLIC ${MUJOCO_INCLUDE_DIR} ${OSMESA_INCLUDE_DIR})
target_link_libraries(gv2r_sim PUBLIC gv2r_hw gv2r_core ${MUJOCO_LIBRARY} ${OSMESA_LIBRARY})
