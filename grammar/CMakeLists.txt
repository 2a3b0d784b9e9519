# heed_grammar: the Constraint Translator (Boost.Spirit X3). Nothing outside this folder
# includes Spirit headers: the one public header is include/grammar/translator.hpp.
# advice.cpp is the only translation unit that instantiates the grammar.
add_library(heed_grammar
  advice.cpp
  front.cpp
  normalise.cpp
  paraphrase.cpp
  resolver.cpp
  translator.cpp)
target_include_directories(heed_grammar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heed_grammar PUBLIC heed_core PRIVATE Boost::headers heed_warnings)

if(HEED_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HEED_BUILD_FUZZ needs clang++ (scripts/build asan)")
  endif()
  # Coverage and sanitizers in the code under test, not only in the fuzz driver.
  set(HEED_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(heed_grammar PRIVATE ${HEED_FUZZ_FLAGS})
  target_compile_options(heed_core PRIVATE ${HEED_FUZZ_FLAGS})
  target_link_options(heed_grammar INTERFACE -fsanitize=address,undefined)
  add_subdirectory(fuzz)
endif()
