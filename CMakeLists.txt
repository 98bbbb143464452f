cmake_minimum_required(VERSION 3.25)
project(odyn VERSION 0.1.0 DESCRIPTION "Full-vehicle multibody and powertrain dynamics" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ODYN_BUILD_TESTS "Build the test suite" ON)
option(ODYN_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(ODYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ODYN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies ODYN_SANITIZE)" OFF)
option(ODYN_BUILD_APPS "Build the odyn command line and the FMU binary" ON)
option(ODYN_PYTHON "Build the Python extension module (pip install . sets it)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(KLU REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the run summary (io), header-only
find_package(CLI11 2 CONFIG REQUIRED)     # the command line of odyn (apps), header-only
# Results as HDF5 (io, Hdf5Writer): Debian's serial library through pkg-config (CMake's
# FindHDF5 would need the C language enabled here and in every consumer).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)

# The revision the summaries name, taken when CMake configures ("unknown" outside git).
set(ODYN_GIT_REVISION unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} OUTPUT_VARIABLE _rev
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rev_ok)
  if(_rev_ok EQUAL 0 AND _rev)
    set(ODYN_GIT_REVISION ${_rev})
  endif()
endif()

add_library(odyn_warnings INTERFACE)
target_compile_options(odyn_warnings INTERFACE -Wall -Wextra -Werror)
if(ODYN_SANITIZE OR ODYN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ODYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ODYN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src)
if(ODYN_BUILD_APPS)
  add_subdirectory(apps)
endif()
# The Python tests (tests/python) load the extension module built here, beside the library
# the rest of the suite uses, rather than building everything a second time through
# `pip install .`: in a test build without sanitizers, when pybind11 and the headers of the
# interpreter the tests run under (python3 on PATH, as tests/python/run_python_tests.sh) are
# there, the module and the package's sources go to build/.../python-package/odyn.
set(ODYN_PYTHON_IN_TREE OFF)
if(NOT ODYN_PYTHON AND NOT SKBUILD AND ODYN_BUILD_TESTS AND NOT ODYN_SANITIZE AND NOT ODYN_FUZZ)
  find_program(ODYN_TEST_PYTHON NAMES python3)
  if(ODYN_TEST_PYTHON)
    set(Python_EXECUTABLE ${ODYN_TEST_PYTHON})
    find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.10 CONFIG QUIET)
    if(Python_FOUND AND pybind11_FOUND)
      set(ODYN_PYTHON_IN_TREE ON)
    endif()
  endif()
endif()
if(ODYN_PYTHON OR ODYN_PYTHON_IN_TREE)
  add_subdirectory(src/python)
endif()
if(ODYN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ODYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ODYN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# Installed package: find_package(odyn) gives odyn::odyn. (Not in a Python wheel, which
# holds the package only.)
if(SKBUILD)
  return()
endif()
include(CMakePackageConfigHelpers)
install(DIRECTORY include/odyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/odyn/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/odyn)
install(TARGETS odyn odyn_modelfile EXPORT odynTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS odyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The shipped models (with their parts, tire files and URDF) and the plot tool, so the
# README's commands work from an installed prefix: share/odyn/models, share/odyn/tools.
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/odyn/models)
install(PROGRAMS tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/odyn/tools)
install(FILES docs/results.md docs/model-format.md docs/cli.md docs/summary.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/odyn/docs)
install(TARGETS odyn_fmu2 LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/odyn)
install(EXPORT odynTargets NAMESPACE odyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odyn)
install(FILES cmake/FindKLU.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odyn)
configure_package_config_file(cmake/odynConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/odynConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/odynConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/odynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/odynConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/odyn)
