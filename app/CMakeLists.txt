# The command line: headless (OSMesa through the GLX shim), no Qt.
add_library(ancf_cli STATIC Cli.cpp RenderCommands.cpp StudyCommand.cpp PlotCommand.cpp ModesCommand.cpp
  BenchCommand.cpp)
target_include_directories(ancf_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancf_cli PUBLIC ancf_core ancf_render_headless PRIVATE ancf_warnings)
# `ancf study` under mpirun: Open MPI (Debian libopenmpi-dev, which VTK already pulls in).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(ancf_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ancf_cli PRIVATE ANCF_HAVE_MPI)
endif()

add_executable(ancf ancf_main.cpp)
target_link_libraries(ancf PRIVATE ancf_cli ancf_warnings)
ancf_headless_executable(ancf)

# The GUI: a separate executable that never loads the OSMesa shim (docs/building.md#two-executables).
if(TARGET ancf_ui)
  add_executable(ancf-gui ancf_gui_main.cpp)
  target_link_libraries(ancf-gui PRIVATE ancf_ui ancf_warnings)
  target_compile_definitions(ancf-gui PRIVATE ANCF_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/fig2a-reconstruction.json")
endif()

# `cmake --install` (docs/building.md#install-and-use-from-your-own-cmake-project): the programs
# into P/bin, the GUI's desktop entry and icon into P/share.
install(TARGETS ancf RUNTIME DESTINATION bin)
if(TARGET ancf-gui)
  install(TARGETS ancf-gui RUNTIME DESTINATION bin)
  install(FILES ancf-gui.desktop DESTINATION share/applications)
  install(FILES ancf-gui.svg DESTINATION share/icons/hicolor/scalable/apps)
endif()

add_subdirectory(python)
