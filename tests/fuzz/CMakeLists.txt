# libFuzzer targets (clang only): configure with -DODYN_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
# (tools/run-fuzz.sh does it). Every odyn source is built with coverage instrumentation
# (-fsanitize=fuzzer-no-link) and ASan+UBSan.
foreach(target fuzz_model_file fuzz_tir_file fuzz_urdf fuzz_short_run)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE odyn_modelfile odyn)
  target_include_directories(${target} PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
