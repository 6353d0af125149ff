# The Qt6 GUI: VTK drawn in a native OpenGL window inside a widget, nodal coordinates edited in a table, the solver on
# a worker thread. Depends on core and render (not on the OSMesa part).
find_package(Qt6 COMPONENTS Widgets OpenGLWidgets Charts)
if(NOT Qt6_FOUND)
  message(WARNING "Qt6 (Widgets, OpenGLWidgets, Charts) not found: the GUI (ancf-gui) is not built")
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_library(ancf_ui STATIC Manipulation.cpp EditRules.cpp GuiStartup.cpp SceneLoad.cpp FrameSampler.cpp SolverWorker.cpp PlateView.cpp PlateWindow.cpp NodeEditor.cpp MainWindow.cpp MainWindowFile.cpp MainWindowPlay.cpp MainWindowExport.cpp MainWindowDrag.cpp LivePlot.cpp Pull.cpp PullTool.cpp ForceArrow.cpp StaticDragWorker.cpp StaticDragTool.cpp LiveControls.cpp Playback.cpp)
target_include_directories(ancf_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ancf_ui PRIVATE ANCF_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(ancf_ui PUBLIC ancf_render Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts PRIVATE ancf_warnings)
set(ANCF_GUI_BUILT ON PARENT_SCOPE)
