#pragma once
// Boost.Fusion adaptation of the AST structs that the grammar fills by attribute propagation.
#include <boost/fusion/include/adapt_struct.hpp>

#include "ast.hpp"

BOOST_FUSION_ADAPT_STRUCT(heed::grammar::ast::Noun, kind, plural)
BOOST_FUSION_ADAPT_STRUCT(heed::grammar::ast::Ref, begin, det, number, adjective, colours, noun, end)
BOOST_FUSION_ADAPT_STRUCT(heed::grammar::ast::Precedence, negated_front, lhs, negated_mid, rel, rhs)
BOOST_FUSION_ADAPT_STRUCT(heed::grammar::ast::Fronted, negated, rel, anchor, subject, then_first)
BOOST_FUSION_ADAPT_STRUCT(heed::grammar::ast::ActionOrder, negated, p, refs, rel, q)
