# A downstream project: builds against an installed ANCF plate library (README.md here).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<the prefix of cmake --install>
cmake_minimum_required(VERSION 3.25)
project(ancf_embed LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ancf CONFIG REQUIRED)
add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE ancf::core)
