# The physics: Eigen and nlohmann-json only. No VTK, no Qt.
# One object library per layer; a layer sees only its own folder and the layers it links, so
# an include against the direction below fails to compile:
#   base ← element ← model ← solve ← multibody, sample ← scene ← run
function(ancf_core_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;USES" ${ARGN})
  add_library(ancf_${name} OBJECT ${L_SOURCES})
  target_include_directories(ancf_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  target_link_libraries(ancf_${name} PUBLIC ${L_USES} PRIVATE ancf_warnings)
endfunction()

ancf_core_layer(base SOURCES base/AtomicFile.cpp base/Material.cpp base/Quadrature.cpp base/TimeFunction.cpp
  USES Eigen3::Eigen)
ancf_core_layer(element SOURCES element/ShapeFunctions.cpp element/Element.cpp element/ElasticKernel.cpp
  element/ElasticByBlocks.cpp USES ancf_base)
# The batched kernel's pointwise loops are vectorized by `#pragma omp simd` (no OpenMP runtime).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ancf_element PRIVATE -fopenmp-simd)
endif()
ancf_core_layer(model SOURCES model/Mesh.cpp model/Model.cpp model/Locate.cpp USES ancf_element)
ancf_core_layer(solve SOURCES solve/Assembly.cpp solve/LinearSolver.cpp solve/ExplicitIntegrator.cpp
  solve/GeneralizedAlpha.cpp solve/Statics.cpp solve/State.cpp solve/MassSolver.cpp solve/StableStep.cpp
  solve/MomentLoad.cpp solve/Modes.cpp USES ancf_model)
# Spectra (header-only, on Eigen) for the eigenmodes of solve/Modes.cpp.
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
target_include_directories(ancf_solve SYSTEM PRIVATE ${SPECTRA_INCLUDE_DIR})
if(OpenMP_CXX_FOUND)
  target_link_libraries(ancf_solve PUBLIC OpenMP::OpenMP_CXX)
endif()
# CHOLMOD (Debian libsuitesparse-dev) for the Newton systems (solve/LinearSolver.hpp).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(ancf_solve SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(ancf_solve PUBLIC ${CHOLMOD_LIBRARY})
ancf_core_layer(multibody SOURCES multibody/Constraint.cpp multibody/Multibody.cpp multibody/SaddlePoint.cpp
  multibody/MultibodyAlpha.cpp multibody/MultibodyStatics.cpp USES ancf_solve)
# Linked into the Python module too (app/python lists the other layers).
set_target_properties(ancf_multibody PROPERTIES POSITION_INDEPENDENT_CODE ON)
ancf_core_layer(sample SOURCES sample/MidSurface.cpp sample/Outline.cpp sample/Profile.cpp USES ancf_model)
ancf_core_layer(scene SOURCES scene/SceneSpec.cpp scene/Scene.cpp scene/MultibodyScene.cpp scene/Eval.cpp
  scene/SceneWrite.cpp USES ancf_multibody ancf_sample nlohmann_json::nlohmann_json)
ancf_core_layer(run SOURCES run/RunSummary.cpp run/EnergyAccount.cpp run/Simulation.cpp run/Outputs.cpp
  run/Checkpoint.cpp run/OutputLock.cpp run/SpaceReserve.cpp run/Run.cpp run/Study.cpp run/SceneModes.cpp
  USES ancf_scene)

# The one library the rest of the project links.
add_library(ancf_core STATIC)
target_link_libraries(ancf_core PUBLIC ancf_base ancf_element ancf_model ancf_solve ancf_multibody ancf_sample
  ancf_scene ancf_run)
