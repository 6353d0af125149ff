# The physics: Eigen and nlohmann-json only. No VTK, no Qt.
add_library(ancf_core STATIC
  Quadrature.cpp ShapeFunctions.cpp Element.cpp Mesh.cpp TimeFunction.cpp Model.cpp
  Assembly.cpp LinearSolver.cpp ExplicitIntegrator.cpp GeneralizedAlpha.cpp Statics.cpp SceneSpec.cpp Scene.cpp MidSurface.cpp Run.cpp Eval.cpp)
target_include_directories(ancf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancf_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ancf_warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(ancf_core PUBLIC OpenMP::OpenMP_CXX)
endif()
