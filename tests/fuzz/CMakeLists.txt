# libFuzzer targets for the parsers outside the grammar (clang only; scripts/fuzz runs them):
# assembly files (TOML), user-study transcripts and demonstration files (heed demo).
set(HEED_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(heed_repl PRIVATE ${HEED_FUZZ_FLAGS})
foreach(name fuzz_assembly fuzz_transcript fuzz_demo)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE heed_repl heed_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
