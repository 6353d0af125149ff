# The command line: headless, no Qt.
add_library(ancf_cli STATIC Cli.cpp)
target_include_directories(ancf_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancf_cli PUBLIC ancf_core PRIVATE ancf_warnings)

add_executable(ancf ancf_main.cpp)
target_link_libraries(ancf PRIVATE ancf_cli ancf_warnings)
