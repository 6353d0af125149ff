# `cmake --install build --prefix P` (docs/building.md#install-and-use-from-your-own-cmake-project):
#   P/bin/ancf, P/bin/ancf-gui                     the programs
#   P/lib/python3.N/dist-packages/ancf/            the Python package (app/python/CMakeLists.txt)
#   P/lib/libancf_core.a, P/include/ancf/*.hpp     the C++ library; <ancf/ancf.hpp> is the umbrella
#   P/lib/cmake/ancf/                              find_package(ancf CONFIG) → target ancf::core
#   P/share/ancf/scenes/, P/share/doc/ancf/        the shipped scenes and the docs
#   P/share/applications/ancf-gui.desktop          the GUI's desktop entry, with its icon
set(ANCF_INSTALL_CMAKEDIR lib/cmake/ancf)

install(TARGETS ancf RUNTIME DESTINATION bin)
if(TARGET ancf-gui)
  install(TARGETS ancf-gui RUNTIME DESTINATION bin)
  install(FILES app/ancf-gui.desktop DESTINATION share/applications)
  install(FILES app/ancf-gui.svg DESTINATION share/icons/hicolor/scalable/apps)
endif()
install(DIRECTORY scenes/ DESTINATION share/ancf/scenes)
install(DIRECTORY docs/ DESTINATION share/doc/ancf)
install(FILES README.md DESTINATION share/doc/ancf)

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
configure_package_config_file(cmake/ancfConfig.cmake.in ${PROJECT_BINARY_DIR}/ancfConfig.cmake
  INSTALL_DESTINATION ${ANCF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ancfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ancfConfig.cmake ${PROJECT_BINARY_DIR}/ancfConfigVersion.cmake
  DESTINATION ${ANCF_INSTALL_CMAKEDIR})

# The check that a downstream project builds against an installed copy (scripts/embed-check.sh:
# install into a temporary prefix, build docs/examples/embed, compare with `ancf run`). Not
# under the sanitizers: the installed library would need them in the downstream link too.
if(ANCF_BUILD_TESTS AND NOT ANCF_SANITIZE)
  add_test(NAME install_embed COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/embed-check.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(install_embed PROPERTIES LABELS install TIMEOUT 600)
endif()
