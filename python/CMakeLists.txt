# The Python module: `import monopod` (python/monopod/__init__.py, the API) over the
# extension monopod._monopod (module.cpp, pybind11), which links the scenarios library and
# the CLI's objects (monopod_cli_core): the same registry, parameters, --set parsing and
# sweep rows as `monopod`. Both libraries are built position-independent for it (a static
# library linked into a shared module; the CLI is built from the same objects).
#
# Build tree: build/python/monopod/ holds __init__.py and the extension, so
#   PYTHONPATH=build/python python3 -c "import monopod"
# Installed: into Debian's python3's site folder under the prefix (/usr/local/lib/python3.11/
# dist-packages for the default prefix; MONOPOD_PYTHON_INSTALL_DIR to choose another).
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set_target_properties(monopod_scenarios PROPERTIES POSITION_INDEPENDENT_CODE ON)
set(package_dir ${CMAKE_BINARY_DIR}/python/monopod)
pybind11_add_module(monopod_python MODULE module.cpp ${MONOPOD_SWEEP_MPI_OFF})
set_target_properties(monopod_python PROPERTIES OUTPUT_NAME _monopod LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(monopod_python PRIVATE monopod_cli_core monopod::scenarios monopod::config monopod_warnings)
# The pure-Python part, copied beside the extension (re-copied when it changes).
configure_file(monopod/__init__.py ${package_dir}/__init__.py COPYONLY)

if(Python3_EXECUTABLE STREQUAL "/usr/bin/python3" AND CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(MONOPOD_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING
    "Where `cmake --install` puts the monopod Python package (relative: under the prefix)")
install(TARGETS monopod_python LIBRARY DESTINATION ${MONOPOD_PYTHON_INSTALL_DIR}/monopod)
install(FILES monopod/__init__.py DESTINATION ${MONOPOD_PYTHON_INSTALL_DIR}/monopod)
