find_package(GTest REQUIRED)
include(GoogleTest)

function(ancf_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ancf_core GTest::gtest_main ancf_warnings)
  target_compile_definitions(${name} PRIVATE
    ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

ancf_test(test_element test_shape_functions.cpp test_element.cpp)
ancf_test(test_scene test_scene.cpp)
ancf_test(test_dynamics test_dynamics.cpp)
ancf_test(test_statics test_statics.cpp)
ancf_test(test_midsurface test_midsurface.cpp)
ancf_test(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE ancf_cli)
ancf_headless_executable(test_cli)
add_dependencies(test_cli ancf)
add_subdirectory(bench)

# render/ tests: headless, with DISPLAY unset so that a broken OSMesa path fails.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
add_executable(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE ancf_core GTest::gtest_main ancf_warnings ${VTK_LIBRARIES})
target_compile_definitions(test_render PRIVATE ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
ancf_headless_executable(test_render)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
