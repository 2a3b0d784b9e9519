# libFuzzer targets for the Constraint Translator (clang only): scripts/fuzz SECONDS runs them.
add_executable(fuzz_translate fuzz_translate.cpp)
target_link_libraries(fuzz_translate PRIVATE heed_grammar heed_warnings)
target_compile_options(fuzz_translate PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_translate PRIVATE -fsanitize=fuzzer,address,undefined)
