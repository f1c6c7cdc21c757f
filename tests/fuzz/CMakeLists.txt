# libFuzzer targets, in the clang sanitizer build (HASHIRE_SANITIZE with clang; scripts/fuzz.sh runs
# each for a bounded time on its seed corpus in corpus/<target>/). The parsers they drive (motion/
# and base/) get libFuzzer's coverage instrumentation, which guides the search; it costs the tests
# of that build little, as no test spends long in a parser.
foreach(library hashire_base hashire_geometry hashire_motion)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
foreach(target fuzz_commands fuzz_script fuzz_bvh fuzz_json)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hashire_motion)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
