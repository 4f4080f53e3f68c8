# gv2r_core: the hardware-agnostic pipeline. Depends on nothing else in the repository and
# never includes MuJoCo or a vendor SDK.
file(GLOB_RECURSE GV2R_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The default configuration is compiled in, so the binary works from any folder.
file(READ ${GV2R_ROOT}/assets/config/default.yaml GV2R_DEFAULT_CONFIG_YAML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/config/default_config.hpp.in
               ${GV2R_GENERATED}/core/config/default_config.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${GV2R_ROOT}/assets/config/default.yaml)

add_library(gv2r_core STATIC ${GV2R_CORE_SOURCES})
target_include_directories(gv2r_core PUBLIC ${GV2R_ROOT} ${GV2R_GENERATED})
target_compile_definitions(gv2r_core PUBLIC GV2R_ASSETS_DIR="${GV2R_ROOT}/assets")
target_link_libraries(gv2r_core PUBLIC Eigen3::Eigen ${OpenCV_LIBS} yaml-cpp
                                       nlohmann_json::nlohmann_json Threads::Threads)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
target_link_libraries(gv2r_core PUBLIC PkgConfig::URDFDOM)
# FFmpeg's own libraries (the ones OpenCV's video backend uses) find damage its decoder conceals.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
target_link_libraries(gv2r_core PRIVATE PkgConfig::LIBAV)
