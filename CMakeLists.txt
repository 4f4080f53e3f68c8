cmake_minimum_required(VERSION 3.22)
project(genvid2robot VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GV2R_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GV2R_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GV2R_WITH_REALSENSE "Build the librealsense2 camera backend (needs librealsense2)" OFF)

# Warnings are errors of style: the project keeps them at zero.
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Exactly the OpenCV modules the code includes (opencv2/<module>.hpp); ${OpenCV_LIBS} then
# names only these (and what they depend on). No highgui: nothing opens a window.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video calib3d photo)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The repository root is the include root: #include "core/verify/rigid_verifier.hpp".
set(GV2R_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(GV2R_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Optional real RGB-D data outside the repository (the scene bundle rigvid-wateringcan/scene),
# found through ONE variable: GV2R_SHARED_DATA_DIR (-DGV2R_SHARED_DATA_DIR=DIR, else the
# environment variable of that name at configure time, else ../shared/data beside the source
# tree). The tests that need it are skipped, naming the variable, when it is absent.
if(DEFINED ENV{GV2R_SHARED_DATA_DIR})
  set(gv2r_shared_default "$ENV{GV2R_SHARED_DATA_DIR}")
else()
  get_filename_component(gv2r_shared_default "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" ABSOLUTE)
endif()
set(GV2R_SHARED_DATA_DIR "${gv2r_shared_default}" CACHE PATH
    "Folder holding the optional real scene bundles used by tests (rigvid-wateringcan/)")
if(NOT EXISTS "${GV2R_SHARED_DATA_DIR}/rigvid-wateringcan/scene")
  message(STATUS "GV2R_SHARED_DATA_DIR (${GV2R_SHARED_DATA_DIR}) holds no "
                 "rigvid-wateringcan/scene: the tests on the real scene bundle will be skipped")
endif()

# Each top-level folder is one library target; later folders are added when they exist.
foreach(dir core hardware sim experiments apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(GV2R_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(GV2R_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
