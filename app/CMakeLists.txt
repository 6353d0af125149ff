# The command line: headless (OSMesa through the GLX shim), no Qt.
add_library(ancf_cli STATIC Cli.cpp RenderCommands.cpp)
target_include_directories(ancf_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancf_cli PUBLIC ancf_core ancf_render_headless PRIVATE ancf_warnings)

add_executable(ancf ancf_main.cpp)
target_link_libraries(ancf PRIVATE ancf_cli ancf_warnings)
ancf_headless_executable(ancf)
