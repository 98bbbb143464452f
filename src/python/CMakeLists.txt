# The Python extension module odyn._odyn (issue 14): the library's model loading, runs,
# stepping and linearization for the package in src/python/odyn. Built by `pip install .`
# (scikit-build-core, pyproject.toml) with Debian's pybind11.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(_odyn bindings.cpp)
target_link_libraries(_odyn PRIVATE odyn odyn_modelfile odyn_warnings)
target_compile_definitions(_odyn PRIVATE ODYN_PY_VERSION="${PROJECT_VERSION}")
install(TARGETS _odyn LIBRARY DESTINATION odyn)
