#pragma once
// The types the advice grammar is instantiated with (X3's config.hpp idiom): the iterator,
// the skipper, and the context that carries the run-time vocabulary and the error record.
#include <boost/spirit/home/x3.hpp>

#include <cstddef>
#include <string>

#include "ast.hpp"

namespace heed::grammar::parser {

namespace x3 = boost::spirit::x3;

using iterator_type = std::string::const_iterator;

}  // namespace heed::grammar::parser

namespace heed::grammar {

/// The assembly-dependent symbol tables (built at run time from the loaded assembly).
struct CompiledSymbols {
  parser::x3::symbols<int> colours;
  parser::x3::symbols<ast::Noun> nouns;
};

}  // namespace heed::grammar

namespace heed::grammar::parser {

/// What one parse needs beyond the text: the vocabulary, where the text begins (for
/// offsets), and the first expectation failure, recorded by the outermost rule's handler.
struct ParseState {
  const CompiledSymbols* symbols = nullptr;
  iterator_type begin;
  bool failed = false;
  std::size_t error_offset = 0;
  std::string expected;
};

struct state_tag;

using skipper_type = x3::ascii::space_type;
using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type = x3::context<state_tag, ParseState, phrase_context_type>;

}  // namespace heed::grammar::parser
