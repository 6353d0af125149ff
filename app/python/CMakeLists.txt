# The `ancf` Python package (docs/python.md): the compiled module _ancf (pybind11) and
# ancf/__init__.py, put together in <build>/python/ancf/ so that PYTHONPATH=<build>/python finds it.
# ANCF_PYTHON is on where pybind11 and Debian's python3 development files are found, and forced
# off under ANCF_SANITIZE (an ASan or TSan module cannot load into an uninstrumented python).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, not a pyenv or venv one earlier on PATH
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
set(ANCF_PYTHON_FOUND OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(ANCF_PYTHON_FOUND ON)
endif()
option(ANCF_PYTHON "Build the ancf Python package (pybind11)" ${ANCF_PYTHON_FOUND})
if(ANCF_SANITIZE)
  set(ANCF_PYTHON OFF CACHE BOOL "Build the ancf Python package (pybind11)" FORCE)
endif()
if(NOT ANCF_PYTHON OR NOT ANCF_PYTHON_FOUND)
  return()
endif()

# A shared module links the core and the headless renderer (ancf.render_png), so their objects
# are position-independent.
set_target_properties(ancf_base ancf_element ancf_model ancf_solve ancf_multibody ancf_sample ancf_scene ancf_run ancf_core
  ancf_render ancf_render_headless ancf_glx_shim PROPERTIES POSITION_INDEPENDENT_CODE ON)
set(ANCF_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/ancf)
pybind11_add_module(_ancf MODULE NO_EXTRAS Module.cpp PySimulation.cpp PyRender.cpp)
# The GLX shim (docs/building.md#osmesa) is exported by the module: the first object in the
# lookup scope of the VTK libraries it loads, so that their GLEW finds OSMesa's GL.
target_sources(_ancf PRIVATE $<TARGET_OBJECTS:ancf_glx_shim>)
target_link_libraries(_ancf PRIVATE ancf_render_headless ancf_core ancf_warnings)
set_target_properties(_ancf PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ANCF_PYTHON_DIR})
configure_file(ancf/__init__.py ${ANCF_PYTHON_DIR}/__init__.py COPYONLY)
configure_file(ancf/mesh.py ${ANCF_PYTHON_DIR}/mesh.py COPYONLY)
set(ANCF_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "python3 of the ancf package")
# Installed where Debian's python3 looks under both /usr and /usr/local (sys.path has
# <prefix>/lib/python3.N/dist-packages for each); every .py the build put next to the module goes too.
set(ANCF_INSTALL_PYTHONDIR lib/python3.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
  "Where cmake --install puts the ancf Python package, under the prefix")
install(TARGETS _ancf LIBRARY DESTINATION ${ANCF_INSTALL_PYTHONDIR}/ancf)
install(DIRECTORY ${ANCF_PYTHON_DIR}/ DESTINATION ${ANCF_INSTALL_PYTHONDIR}/ancf
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
