# libFuzzer targets (clang only): scripts/fuzz.sh builds this folder with -DHASHIRE_FUZZ=ON and runs
# each target for a bounded time on its seed corpus in corpus/<target>/.
foreach(target fuzz_commands fuzz_script fuzz_bvh)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hashire_motion)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
