# One GoogleTest executable per top-level folder (tests/<folder>/**/*_test.cc, the folders below
# mirroring the source tree: tests/core/tracking/ tests core/tracking/), discovered by
# ctest test by test. Tests read the shared real data from GV2R_SHARED_DATA_DIR and write
# into the build tree.
set(GV2R_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)

function(gv2r_add_test_suite folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  set(target gv2r_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    GV2R_SHARED_DATA_DIR="${GV2R_SHARED_DATA_DIR}"
    GV2R_TEST_OUTPUT_DIR="${GV2R_TEST_OUTPUT_DIR}/${folder}"
    GV2R_SOURCE_DIR="${GV2R_ROOT}")
  if(TARGET genvid2robot)
    add_dependencies(${target} genvid2robot)
    target_compile_definitions(${target} PRIVATE GV2R_CLI_PATH="$<TARGET_FILE:genvid2robot>")
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")
endfunction()

gv2r_add_test_suite(core gv2r_core)
if(TARGET gv2r_hw)
  gv2r_add_test_suite(hardware gv2r_hw gv2r_core)
endif()
if(TARGET gv2r_sim)
  gv2r_add_test_suite(sim gv2r_sim gv2r_hw gv2r_core)
endif()
if(TARGET gv2r_exp)
  # The experiments library links the twin and the hardware libraries when they exist.
  set(GV2R_EXP_TEST_LIBS gv2r_exp)
  foreach(lib gv2r_sim gv2r_hw)
    if(TARGET ${lib})
      list(APPEND GV2R_EXP_TEST_LIBS ${lib})
    endif()
  endforeach()
  gv2r_add_test_suite(experiments ${GV2R_EXP_TEST_LIBS} gv2r_core)
  # Seeded mutations of every input file (tests/fuzz/file_fuzz_test.cc): tried / refused /
  # correct / crash counts on stdout.
  gv2r_add_test_suite(fuzz ${GV2R_EXP_TEST_LIBS} gv2r_core)
endif()
gv2r_add_test_suite(apps gv2r_core)
