find_package(GTest REQUIRED)
include(GoogleTest)

# ancf_test(NAME name SOURCES file... [LIBS lib...] [INCLUDES dir...] [DEPENDS target...]
#           [HEADLESS] [OWN_MAIN] [XVFB [TEST_NAME name]] [TIMEOUT s] [TSAN_TIMEOUT s] [LABELS label...]
#           [ENV VAR=value...] [ENV_MODIFICATION op...] [LONG_FILTER pattern])
# One test executable (f3d's f3d_test() is the model): linked to ancf_core and GTest's main
# unless LIBS / OWN_MAIN say otherwise, its tests discovered one by one (TIMEOUT, default 900,
# 1800 in a sanitized build; LABELS; ENV / ENV_MODIFICATION as ctest's ENVIRONMENT /
# ENVIRONMENT_MODIFICATION). HEADLESS:
# OSMesa rendering. XVFB: one test (TEST_NAME, default NAME) under xvfb-run instead of discovery (a native OpenGL
# window). LONG_FILTER: the tests that match the gtest pattern are labelled `long`. Under
# -DANCF_SANITIZE=thread the suppressions' environment is added, with TSAN_TIMEOUT where given.
function(ancf_test)
  cmake_parse_arguments(T "HEADLESS;OWN_MAIN;XVFB" "NAME;TEST_NAME;TIMEOUT;TSAN_TIMEOUT;LONG_FILTER"
                        "SOURCES;LIBS;INCLUDES;DEPENDS;LABELS;ENV;ENV_MODIFICATION" ${ARGN})
  if(NOT T_LIBS)
    set(T_LIBS ancf_core)
  endif()
  if(T_OWN_MAIN)
    list(APPEND T_LIBS GTest::gtest)
  else()
    list(APPEND T_LIBS GTest::gtest_main)
  endif()
  if(NOT T_TIMEOUT)
    # A sanitized build runs about ten times slower: its long tests take minutes each, more on a
    # machine that is busy with other work (MultibodySouthwellLong.MeshStudy passed 900 s there).
    if(ANCF_SANITIZE)
      set(T_TIMEOUT 1800)
    else()
      set(T_TIMEOUT 900)
    endif()
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} ancf_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    ANCF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANCF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(T_INCLUDES)
    target_include_directories(${T_NAME} PRIVATE ${T_INCLUDES})
  endif()
  if(T_HEADLESS)
    ancf_headless_executable(${T_NAME})
  endif()
  if(T_DEPENDS)
    add_dependencies(${T_NAME} ${T_DEPENDS})
  endif()
  set(props TIMEOUT ${T_TIMEOUT})
  if(T_ENV_MODIFICATION)
    list(APPEND props ENVIRONMENT_MODIFICATION "${T_ENV_MODIFICATION}")
  endif()
  if(ANCF_TSAN_ENV AND T_TSAN_TIMEOUT)
    set(props TIMEOUT ${T_TSAN_TIMEOUT} ENVIRONMENT "${ANCF_TSAN_ENV}")
  elseif(T_ENV)
    list(APPEND props ENVIRONMENT "${T_ENV}")
  endif()
  if(NOT T_TEST_NAME)
    set(T_TEST_NAME ${T_NAME})
  endif()
  if(T_XVFB)
    find_program(XVFB_RUN xvfb-run REQUIRED)
    add_test(NAME ${T_TEST_NAME} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${T_NAME}>)
    set_tests_properties(${T_TEST_NAME} PROPERTIES ${props})
  elseif(T_LONG_FILTER)
    gtest_discover_tests(${T_NAME} TEST_FILTER "-${T_LONG_FILTER}" DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
    gtest_discover_tests(${T_NAME} TEST_FILTER "${T_LONG_FILTER}" DISCOVERY_TIMEOUT 60 PROPERTIES ${props} LABELS long)
  elseif(T_LABELS)
    gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES ${props} LABELS ${T_LABELS})
  else()
    gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
  endif()
endfunction()

ancf_test(NAME test_element SOURCES test_shape_functions.cpp test_element.cpp)
ancf_test(NAME test_scene SOURCES test_scene.cpp)
ancf_test(NAME test_parametric_mesh SOURCES test_parametric_mesh.cpp)
ancf_test(NAME test_dynamics SOURCES test_dynamics.cpp)
ancf_test(NAME test_solvers SOURCES test_solvers.cpp LONG_FILTER "StableStepLong.*")
ancf_test(NAME test_study SOURCES test_study.cpp)
ancf_test(NAME test_statics SOURCES test_statics.cpp)
ancf_test(NAME test_static_drag SOURCES test_static_drag.cpp)
ancf_test(NAME test_arc_length SOURCES test_arc_length.cpp)
ancf_test(NAME test_multibody SOURCES test_multibody.cpp)
ancf_test(NAME test_multibody_southwell SOURCES test_multibody_southwell.cpp LONG_FILTER "MultibodySouthwellLong.*")
ancf_test(NAME test_moment_load SOURCES test_moment_load.cpp)
ancf_test(NAME test_element_autodiff SOURCES test_element_autodiff.cpp)
ancf_test(NAME test_material_law SOURCES test_material_law.cpp)
ancf_test(NAME test_formulation SOURCES test_formulation.cpp AnsReference.cpp)
ancf_test(NAME test_formulation_output SOURCES test_formulation_output.cpp)
ancf_test(NAME test_modes SOURCES test_modes.cpp LIBS ancf_core ancf_cli HEADLESS)
ancf_test(NAME test_bench SOURCES test_bench.cpp LIBS ancf_core ancf_cli HEADLESS)
# Benchmarks that take seconds: label `long` (ctest -L long / -LE long); CI runs them too.
ancf_test(NAME test_benchmarks_long SOURCES test_benchmarks_long.cpp LABELS long)
ancf_test(NAME test_checkpoint SOURCES test_checkpoint.cpp)
ancf_test(NAME test_pull SOURCES test_pull.cpp test_live_edits.cpp)
# Stability at the extremes (docs/extremes.md); ExtremesLong.* take tens of seconds: label `long`.
ancf_test(NAME test_extremes SOURCES test_extremes.cpp LONG_FILTER "ExtremesLong.*")
ancf_test(NAME test_fuzz SOURCES test_fuzz.cpp LIBS ancf_core ancf_cli HEADLESS DEPENDS ancf)
ancf_test(NAME test_midsurface SOURCES test_midsurface.cpp)
ancf_test(NAME test_cli SOURCES test_cli.cpp LIBS ancf_core ancf_cli HEADLESS DEPENDS ancf)
ancf_test(NAME test_cli_messages SOURCES test_cli_messages.cpp LIBS ancf_core ancf_cli HEADLESS DEPENDS ancf)
ancf_test(NAME test_output_folder SOURCES test_output_folder.cpp LIBS ancf_core ancf_cli HEADLESS DEPENDS ancf)
# `ancf study` serial, with --jobs 2 and under mpirun -n 2: the same study.
find_program(MPIRUN mpirun)
if(MPIRUN)
  add_test(NAME study_serial_jobs_and_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_parallel.sh
           $<TARGET_FILE:ancf> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-out/study-parallel)
  set_tests_properties(study_serial_jobs_and_mpi PROPERTIES TIMEOUT 300)
endif()
# The check that a downstream project builds against an installed copy (scripts/embed-check.sh:
# install into a temporary prefix, build docs/examples/embed, compare with `ancf run`). Not
# under the sanitizers: the installed library would need them in the downstream link too.
if(NOT ANCF_SANITIZE)
  add_test(NAME install_embed COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/embed-check.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(install_embed PROPERTIES LABELS install TIMEOUT 600)
endif()

add_subdirectory(bench)

# render/ tests: headless, with DISPLAY unset so that a broken OSMesa path fails.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
# INCLUDES: it tests render/'s internals too.
ancf_test(NAME test_render SOURCES test_render.cpp LIBS ancf_core ${VTK_LIBRARIES} INCLUDES ${ANCF_RENDER_PRIVATE}
          HEADLESS TIMEOUT 600 ENV_MODIFICATION "DISPLAY=unset:")

# The GUI under Xvfb (its 3D view is a native OpenGL window, which Qt's offscreen platform cannot host).
if(TARGET ancf_ui)
  find_package(Qt6 COMPONENTS Test REQUIRED)
  # DEPENDS ancf: Save's test runs `ancf validate`.
  ancf_test(NAME test_ui SOURCES test_ui.cpp test_ui_open.cpp LIBS ancf_ui Qt6::Test OWN_MAIN DEPENDS ancf XVFB TEST_NAME ui_under_xvfb
            TIMEOUT 300 TSAN_TIMEOUT 3000)
  # The direct-manipulation maths and Save's scene writer, without a window or X.
  ancf_test(NAME test_ui_manipulation SOURCES test_ui_manipulation.cpp test_ui_scene_write.cpp test_ui_edit_rules.cpp test_ui_static_drag_worker.cpp test_ui_playback.cpp test_ui_scene_load.cpp LIBS ancf_ui
            DEPENDS ancf ancf-gui TIMEOUT 120 TSAN_TIMEOUT 600)
endif()

# The Python package (app/python, docs/python.md) under pytest, against the CLI (ANCF_EXE) too.
if(TARGET _ancf)
  add_test(NAME python_ancf COMMAND ${ANCF_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_ancf PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;ANCF_EXE=$<TARGET_FILE:ancf>")
  # The notebook (docs/examples/pendulum.ipynb) executed as CI would (Debian's jupyter-nbconvert
  # and python3-ipykernel); the executed copy and Jupyter's files go to the build tree, never
  # over the committed notebook.
  set(notebook_dir ${CMAKE_CURRENT_BINARY_DIR}/notebook)
  add_test(NAME notebook_pendulum COMMAND ${ANCF_PYTHON_EXECUTABLE} -m jupyter nbconvert --to notebook --execute
           --ExecutePreprocessor.timeout=300 --output-dir ${notebook_dir}
           ${CMAKE_SOURCE_DIR}/docs/examples/pendulum.ipynb)
  set_tests_properties(notebook_pendulum PROPERTIES TIMEOUT 400 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;JUPYTER_RUNTIME_DIR=${notebook_dir}/runtime;IPYTHONDIR=${notebook_dir}/ipython;MPLCONFIGDIR=${notebook_dir}/matplotlib")
endif()
