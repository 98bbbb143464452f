# The Python extension module odyn._odyn (issue 14): the library's model loading, runs,
# stepping and linearization for the package in src/python/odyn. Built by `pip install .`
# (scikit-build-core, pyproject.toml) with Debian's pybind11.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(_odyn bindings.cpp)
target_link_libraries(_odyn PRIVATE odyn odyn_modelfile odyn_warnings)
target_compile_definitions(_odyn PRIVATE ODYN_PY_VERSION="${PROJECT_VERSION}")
install(TARGETS _odyn LIBRARY DESTINATION odyn)
if(ODYN_PYTHON_IN_TREE)
  # The package as the Python tests import it (PYTHONPATH=python-package): its sources
  # copied beside the module after each build of it.
  set(_pkg ${CMAKE_BINARY_DIR}/python-package/odyn)
  set_target_properties(_odyn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/odyn/*.py)
  add_custom_command(TARGET _odyn POST_BUILD COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_sources} ${_pkg})
endif()
