cmake_minimum_required(VERSION 3.25)
# C as well as C++: VTK's CMake config needs C for its MPI checks (docs/building.md#cmake-traps).
project(ancf_plate VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ANCF_SANITIZE: OFF; ON = AddressSanitizer + UndefinedBehaviorSanitizer; thread = ThreadSanitizer
# (OpenMP off: libgomp is not instrumented; tests run with tests/tsan.supp, which silences only
# third-party code: Mesa, Qt, VTK internals).
set(ANCF_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON (AddressSanitizer + UBSan) or thread (ThreadSanitizer)")
set_property(CACHE ANCF_SANITIZE PROPERTY STRINGS OFF ON thread)
option(ANCF_WERROR "Treat warnings as errors" ON)
option(ANCF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ANCF_OPENMP "Assemble elements in parallel with OpenMP" ON)
# Off by default so that a build runs on any x86-64; on, the kernels use the machine's AVX2 /
# AVX-512 and FMA (docs/performance.md has both).
option(ANCF_NATIVE "Compile for this machine's own instruction set (-march=native)" OFF)
if(ANCF_NATIVE)
  add_compile_options(-march=native)
endif()

# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
add_library(ancf_warnings INTERFACE)
target_compile_options(ancf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference
  -Wdouble-promotion -Wformat=2 -Wno-restrict $<$<BOOL:${ANCF_WERROR}>:-Werror>
  # GCC 12 reports maybe-uninitialized inside std::regex/std::function with ASan and inside
  # Eigen's AVX-512 intrinsics with -march=native (false positives).
  $<$<OR:$<BOOL:${ANCF_SANITIZE}>,$<BOOL:${ANCF_NATIVE}>>:-Wno-maybe-uninitialized>
  $<$<BOOL:${ANCF_NATIVE}>:-Wno-null-dereference>)
if(ANCF_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
  set(ANCF_OPENMP OFF CACHE BOOL "Assemble elements in parallel with OpenMP" FORCE)
  # GCC 12 reports null-dereference inside Eigen's sparse Ref with -fsanitize=thread (false positive).
  target_compile_options(ancf_warnings INTERFACE -Wno-null-dereference)
  set(ANCF_TSAN_ENV "TSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/tsan.supp:second_deadlock_stack=1:history_size=4")
elseif(ANCF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NOT ANCF_OPENMP)  # the `#pragma omp parallel` of the assembly are then plain loops
  target_compile_options(ancf_warnings INTERFACE -Wno-unknown-pragmas)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
if(ANCF_OPENMP)
  find_package(OpenMP)
endif()

enable_testing()
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)
# `cmake --install` (docs/building.md#install-and-use-from-your-own-cmake-project): the rules for
# the programs are in app/, the library's and its CMake package's in core/, the Python package's
# in app/python/; here the shipped scenes and the docs, into P/share.
install(DIRECTORY scenes/ DESTINATION share/ancf/scenes)
install(DIRECTORY docs/ DESTINATION share/doc/ancf)
install(FILES README.md DESTINATION share/doc/ancf)
if(ANCF_BUILD_TESTS)
  add_subdirectory(tests)
endif()
