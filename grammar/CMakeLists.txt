# heed_grammar: the Constraint Translator (Boost.Spirit X3). Nothing outside this folder
# includes Spirit headers: the public front is translator.hpp (and front.hpp/ast.hpp, plain C++).
# advice.cpp is the only translation unit that instantiates the grammar.
add_library(heed_grammar
  advice.cpp
  front.cpp
  translator.cpp)
target_include_directories(heed_grammar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heed_grammar PUBLIC heed_core PRIVATE Boost::headers heed_warnings)
