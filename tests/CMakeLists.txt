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
ancf_test(test_solvers test_solvers.cpp)
ancf_test(test_study test_study.cpp)
ancf_test(test_statics test_statics.cpp)
ancf_test(test_moment_load test_moment_load.cpp)
ancf_test(test_element_autodiff test_element_autodiff.cpp)
ancf_test(test_modes test_modes.cpp)
target_link_libraries(test_modes PRIVATE ancf_cli)
ancf_headless_executable(test_modes)
# Benchmarks that take seconds: label `long` (ctest -L long / -LE long); CI runs them too.
add_executable(test_benchmarks_long test_benchmarks_long.cpp)
target_link_libraries(test_benchmarks_long PRIVATE ancf_core GTest::gtest_main ancf_warnings)
target_compile_definitions(test_benchmarks_long PRIVATE ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_benchmarks_long DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS long)
ancf_test(test_checkpoint test_checkpoint.cpp)
ancf_test(test_fuzz test_fuzz.cpp)
ancf_test(test_midsurface test_midsurface.cpp)
ancf_test(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE ancf_cli)
ancf_headless_executable(test_cli)
add_dependencies(test_cli ancf)
# `ancf study` serial, with --jobs 2 and under mpirun -n 2: the same study.
find_program(MPIRUN mpirun)
if(MPIRUN)
  add_test(NAME study_serial_jobs_and_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_parallel.sh
           $<TARGET_FILE:ancf> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-out/study-parallel)
  set_tests_properties(study_serial_jobs_and_mpi PROPERTIES TIMEOUT 300)
endif()
add_subdirectory(bench)

# render/ tests: headless, with DISPLAY unset so that a broken OSMesa path fails.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
add_executable(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE ancf_core GTest::gtest_main ancf_warnings ${VTK_LIBRARIES})
target_include_directories(test_render PRIVATE ${ANCF_RENDER_PRIVATE})  # tests render/'s internals too
target_compile_definitions(test_render PRIVATE ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
ancf_headless_executable(test_render)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# The GUI under Xvfb (Qt's offscreen platform cannot host QOpenGLWidget; NOTES.md).
if(TARGET ancf_ui)
  find_package(Qt6 COMPONENTS Test REQUIRED)
  add_executable(test_ui test_ui.cpp)
  target_link_libraries(test_ui PRIVATE ancf_ui Qt6::Test GTest::gtest ancf_warnings)
  target_compile_definitions(test_ui PRIVATE ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(test_ui ancf)  # Save's test runs `ancf validate`
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_test(NAME ui_under_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_ui>)
  set_tests_properties(ui_under_xvfb PROPERTIES TIMEOUT 300)
  # The direct-manipulation maths and Save's scene writer, without a window or X.
  add_executable(test_ui_manipulation test_ui_manipulation.cpp test_ui_scene_write.cpp)
  target_link_libraries(test_ui_manipulation PRIVATE ancf_ui GTest::gtest_main ancf_warnings)
  target_compile_definitions(test_ui_manipulation PRIVATE ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(test_ui_manipulation ancf)
  gtest_discover_tests(test_ui_manipulation DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
