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
  element/ElasticByBlocks.cpp element/AssumedStrain.cpp USES ancf_base)
# The batched kernel's pointwise loops are vectorized by `#pragma omp simd` (no OpenMP runtime).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ancf_element PRIVATE -fopenmp-simd)
endif()
ancf_core_layer(model SOURCES model/Mesh.cpp model/ParametricMesh.cpp model/Model.cpp model/Locate.cpp
  USES ancf_element)
ancf_core_layer(solve SOURCES solve/Assembly.cpp solve/LinearSolver.cpp solve/ExplicitIntegrator.cpp
  solve/GeneralizedAlpha.cpp solve/Statics.cpp solve/ArcLength.cpp solve/State.cpp solve/MassSolver.cpp solve/StableStep.cpp
  solve/MomentLoad.cpp solve/Modes.cpp solve/Pull.cpp solve/PullSpring.cpp solve/StaticDrag.cpp USES ancf_model)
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
ancf_core_layer(sample SOURCES sample/MidSurface.cpp sample/Outline.cpp sample/Profile.cpp USES ancf_model)
ancf_core_layer(scene SOURCES scene/SceneSpec.cpp scene/Scene.cpp scene/CurvedMesh.cpp scene/MultibodyScene.cpp
  scene/Eval.cpp scene/SceneWrite.cpp USES ancf_multibody ancf_sample nlohmann_json::nlohmann_json)
ancf_core_layer(run SOURCES run/RunSummary.cpp run/EnergyAccount.cpp run/Simulation.cpp run/Outputs.cpp
  run/Checkpoint.cpp run/OutputLock.cpp run/OutputFolder.cpp run/SpaceReserve.cpp run/Run.cpp run/Study.cpp run/SceneModes.cpp run/PullsCsv.cpp run/LiveEdits.cpp
  run/Bench.cpp USES ancf_scene)
# What `ancf bench` reports of the build it measures.
string(TOUPPER "${CMAKE_BUILD_TYPE}" ANCF_BUILD_TYPE_UPPER)
set(ANCF_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ANCF_BUILD_TYPE_UPPER}}")
if(ANCF_NATIVE)
  string(APPEND ANCF_BUILD_FLAGS " -march=native")
endif()
string(STRIP "${ANCF_BUILD_FLAGS}" ANCF_BUILD_FLAGS)
set_source_files_properties(run/Bench.cpp PROPERTIES COMPILE_DEFINITIONS
  "ANCF_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";ANCF_BUILD_FLAGS=\"${ANCF_BUILD_FLAGS}\";ANCF_VERSION=\"${PROJECT_VERSION}\"")

# The one library the rest of the project links, and the one installed (ancf::core, its install rules below):
# the layers' objects go into it; their include folders and links hold in the build tree only.
add_library(ancf_core STATIC)
foreach(layer base element model solve multibody sample scene run)
  target_link_libraries(ancf_core PUBLIC $<BUILD_INTERFACE:ancf_${layer}>)
endforeach()
target_include_directories(ancf_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

# `cmake --install` of the C++ library (docs/building.md#install-and-use-from-your-own-cmake-project):
#   P/lib/libancf_core.a, P/include/ancf/*.hpp (<ancf/ancf.hpp> is the umbrella), P/lib/cmake/ancf/
#   (find_package(ancf CONFIG) → target ancf::core, written from core/ancfConfig.cmake.in).
set(ANCF_INSTALL_CMAKEDIR lib/cmake/ancf)
# The core headers include each other by bare names from their layer folders, so they are
# installed side by side in one folder, include/ancf/ (a name used twice would clash there).
file(GLOB_RECURSE ANCF_CORE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.hpp)
set(names)
foreach(h ${ANCF_CORE_HEADERS})
  get_filename_component(n ${h} NAME)
  if(n IN_LIST names)
    message(FATAL_ERROR "two core headers are named ${n}: they cannot both be installed into include/ancf/")
  endif()
  list(APPEND names ${n})
endforeach()
install(FILES ${ANCF_CORE_HEADERS} DESTINATION include/ancf)

# ancf::core: the static library with what a program that links it needs (the layers' include
# folders and links are build-tree only, core/CMakeLists.txt); ancfConfig.cmake finds them again.
add_library(ancf::core ALIAS ancf_core)
set_target_properties(ancf_core PROPERTIES EXPORT_NAME core)
target_include_directories(ancf_core INTERFACE $<INSTALL_INTERFACE:include>)
target_compile_features(ancf_core INTERFACE $<INSTALL_INTERFACE:cxx_std_20>)
target_link_libraries(ancf_core INTERFACE $<INSTALL_INTERFACE:Eigen3::Eigen> $<INSTALL_INTERFACE:nlohmann_json::nlohmann_json>
  $<INSTALL_INTERFACE:ancf::cholmod>)
if(OpenMP_CXX_FOUND)
  target_link_libraries(ancf_core INTERFACE $<INSTALL_INTERFACE:OpenMP::OpenMP_CXX>)
endif()
install(TARGETS ancf_core EXPORT ancfTargets ARCHIVE DESTINATION lib)
install(EXPORT ancfTargets NAMESPACE ancf:: DESTINATION ${ANCF_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
set(ANCF_CONFIG_OPENMP OFF)
if(OpenMP_CXX_FOUND)
  set(ANCF_CONFIG_OPENMP ON)
endif()
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/ancfConfig.cmake.in ${PROJECT_BINARY_DIR}/ancfConfig.cmake
  INSTALL_DESTINATION ${ANCF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ancfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ancfConfig.cmake ${PROJECT_BINARY_DIR}/ancfConfigVersion.cmake
  DESTINATION ${ANCF_INSTALL_CMAKEDIR})
