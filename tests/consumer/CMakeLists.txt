# A tiny downstream project: finds the installed odyn package and links odyn::odyn.
cmake_minimum_required(VERSION 3.25)
project(odyn_consumer LANGUAGES CXX)
find_package(odyn REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE odyn::odyn)
