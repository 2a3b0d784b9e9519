# heed_grammar: the Constraint Translator (Boost.Spirit X3). Nothing outside this folder
# includes Spirit headers: the one public header is include/grammar/translator.hpp.
# advice.cpp is the only translation unit that instantiates the grammar.

# The English lexicon (english.hpp), generated at build time from WordNet (wordnet-base) and
# Hunspell's en_US dictionary (hunspell-en-us) into two sorted tables: nothing is loaded when
# Heed starts, and nothing of either package is needed to run it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(HEED_WORDNET_DIR /usr/share/wordnet CACHE PATH "WordNet's dictionary files (index.noun, verb.exc, ...)")
set(HEED_HUNSPELL_DIC /usr/share/hunspell/en_US.dic CACHE FILEPATH "Hunspell's en_US word list")
foreach(needed ${HEED_WORDNET_DIR}/index.noun ${HEED_WORDNET_DIR}/data.noun ${HEED_HUNSPELL_DIC})
  if(NOT EXISTS ${needed})
    message(FATAL_ERROR "${needed} is missing: the English lexicon is made from Debian's wordnet-base and "
                        "hunspell-en-us (scripts/install-deps installs them)")
  endif()
endforeach()
set(HEED_WORDNET_FILES)
foreach(pos noun verb adj adv)
  list(APPEND HEED_WORDNET_FILES ${HEED_WORDNET_DIR}/index.${pos} ${HEED_WORDNET_DIR}/${pos}.exc)
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/english_data.cpp
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_english.py ${HEED_WORDNET_DIR}
          ${HEED_HUNSPELL_DIC} ${CMAKE_CURRENT_BINARY_DIR}/english_data.cpp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_english.py ${HEED_WORDNET_FILES} ${HEED_WORDNET_DIR}/data.noun
          ${HEED_HUNSPELL_DIC}
  COMMENT "Making the English lexicon from WordNet and Hunspell"
  VERBATIM)
# Its word list is one long string literal (longer than the 65,536 characters the standard
# promises; gcc and clang take it).
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/english_data.cpp PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)

add_library(heed_grammar
  advice.cpp
  english.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/english_data.cpp
  freedom.cpp
  remarks.cpp
  front.cpp
  normalise.cpp
  paraphrase.cpp
  resolver.cpp
  translator.cpp)
target_include_directories(heed_grammar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heed_grammar PUBLIC heed_core PRIVATE Boost::headers heed_warnings)
# advice.cpp (Spirit X3) and the lexicon's data stay alone (heed_unity_group, CMakeLists.txt).
heed_unity_group(heed_grammar words english.cpp freedom.cpp remarks.cpp front.cpp normalise.cpp paraphrase.cpp
  resolver.cpp translator.cpp)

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
