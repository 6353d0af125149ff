# VTK 9.1 (Debian, GLX build) rendered headless through OSMesa (docs/building.md#osmesa). Depends on core only.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType RenderingLabel
  RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
  IOXML IOImage IOLegacy InteractionStyle)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Public headers (this folder) take and give plain arrays and core types; VTK objects and the
# OSMesa window stay in private/, which only render/'s own sources (and its tests) see.
set(ANCF_RENDER_PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private CACHE INTERNAL "render/'s private headers")

# ancf_render: the plate scene, VTK files, PNG frames and movies, window-agnostic; safe for the
# GUI (no OSMesa).
add_library(ancf_render STATIC private/SurfacePolyData.cpp SurfacePipeline.cpp ColorMap.cpp ModelMarks.cpp
  BodyMarks.cpp HandleOverlay.cpp VtkExport.cpp Frame.cpp Movie.cpp)
target_include_directories(ancf_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${ANCF_RENDER_PRIVATE})
target_link_libraries(ancf_render PUBLIC ancf_core ${VTK_LIBRARIES} PRIVATE ancf_warnings)
vtk_module_autoinit(TARGETS ancf_render MODULES ${VTK_LIBRARIES})

# ancf_render_headless: OSMesa windows, offscreen frames, plots. Only for headless programs.
add_library(ancf_render_headless STATIC private/OsMesaWindow.cpp Offscreen.cpp Plots.cpp)
target_include_directories(ancf_render_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${ANCF_RENDER_PRIVATE})
# OSMesa first, so that its GL entry points win over the GLX/GLVND ones (docs/building.md#osmesa).
target_link_libraries(ancf_render_headless PUBLIC PkgConfig::OSMESA ancf_render PRIVATE ${VTK_LIBRARIES} ancf_warnings)
vtk_module_autoinit(TARGETS ancf_render_headless MODULES ${VTK_LIBRARIES})

# The GLX shim for headless executables (never for the GUI). Link with
# ancf_headless_executable(target).
add_library(ancf_glx_shim OBJECT private/GlxShim.cpp)
target_link_libraries(ancf_glx_shim PRIVATE PkgConfig::OSMESA)
function(ancf_headless_executable target)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:ancf_glx_shim>)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  target_link_libraries(${target} PRIVATE ancf_render_headless)
endfunction()
