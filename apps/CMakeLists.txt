add_executable(odyn_cli odyn.cpp)
set_target_properties(odyn_cli PROPERTIES OUTPUT_NAME odyn)
target_link_libraries(odyn_cli PRIVATE odyn odyn_modelfile odyn_fmi odyn_warnings CLI11::CLI11)
# `odyn export-fmu` packs the FMU binary: beside the executable in the build tree, under
# the library folder when installed.
add_dependencies(odyn_cli odyn_fmu2)
target_compile_definitions(odyn_cli PRIVATE ODYN_INSTALLED_FMU_BINARY="${CMAKE_INSTALL_LIBDIR}/odyn/odyn_fmu2.so")
