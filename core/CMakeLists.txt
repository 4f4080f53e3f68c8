# gv2r_core: the hardware-agnostic pipeline. Depends on nothing else in the repository and
# never includes MuJoCo or a vendor SDK.
file(GLOB_RECURSE GV2R_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The default configuration is compiled in, so the binary works from any folder.
file(READ ${GV2R_ROOT}/assets/config/default.yaml GV2R_DEFAULT_CONFIG_YAML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/config/default_config.hpp.in
               ${GV2R_GENERATED}/core/config/default_config.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${GV2R_ROOT}/assets/config/default.yaml)

# The commit the binary is built from (core/common/build_commit.hpp), refreshed at every build.
set(GV2R_BUILD_COMMIT_SOURCE ${GV2R_GENERATED}/core/common/build_commit.cpp)
set(GV2R_BUILD_COMMIT_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${GV2R_ROOT}
    -DOUTPUT=${GV2R_BUILD_COMMIT_SOURCE} -P ${GV2R_ROOT}/cmake/write_build_commit.cmake)
execute_process(COMMAND ${GV2R_BUILD_COMMIT_COMMAND})
add_custom_target(gv2r_build_commit COMMAND ${GV2R_BUILD_COMMIT_COMMAND}
                  BYPRODUCTS ${GV2R_BUILD_COMMIT_SOURCE} VERBATIM)

add_library(gv2r_core STATIC ${GV2R_CORE_SOURCES} ${GV2R_BUILD_COMMIT_SOURCE})
add_dependencies(gv2r_core gv2r_build_commit)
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
