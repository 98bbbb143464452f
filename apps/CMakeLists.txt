add_executable(odyn_cli odyn.cpp)
set_target_properties(odyn_cli PROPERTIES OUTPUT_NAME odyn)
target_link_libraries(odyn_cli PRIVATE odyn odyn_modelfile odyn_warnings)
