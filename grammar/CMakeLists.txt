# heed_grammar: the Constraint Translator (Boost.Spirit X3). Nothing outside this folder
# includes Spirit headers.
