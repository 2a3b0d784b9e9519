#pragma once
// Declares the outermost rule of the advice grammar (defined in advice_def.hpp, instantiated
// once in advice.cpp).
#include <boost/spirit/home/x3.hpp>

#include <vector>

#include "ast.hpp"
#include "config.hpp"

namespace heed::grammar::parser {

struct sentence_class;
using sentence_type = x3::rule<sentence_class, std::vector<ast::Clause>>;
BOOST_SPIRIT_DECLARE(sentence_type)

}  // namespace heed::grammar::parser

namespace heed::grammar {
parser::sentence_type const& sentence_rule();
}  // namespace heed::grammar
