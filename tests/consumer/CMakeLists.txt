# A tiny downstream project: finds the installed odyn package and links odyn::odyn, and
# odyn::modelfile (the model-file reader) as the build tree names it.
cmake_minimum_required(VERSION 3.25)
project(odyn_consumer LANGUAGES CXX)
find_package(odyn REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE odyn::odyn)
add_executable(consumer_modelfile main_modelfile.cpp)
target_link_libraries(consumer_modelfile PRIVATE odyn::modelfile)
