// The learner's settings (learn/hyperparameters.hpp): method names and the exact refusals
// of validate().
#include <gtest/gtest.h>

#include "heed/learn/hyperparameters.hpp"

namespace heed::learn {
namespace {

std::string refusal(const Hyperparameters& h) {
  auto d = validate(h);
  return d ? d->message : "";
}

TEST(Hyperparameters, MethodNames) {
  for (Method m : kAllMethods) EXPECT_EQ(parse_method(to_string(m)), m);
  EXPECT_EQ(to_string(Method::IrlPbrs), "irl-pbrs");
  EXPECT_EQ(to_string(Method::Improved), "improved");
  EXPECT_EQ(parse_method("IRL-PBRS"), Method::IrlPbrs);
  EXPECT_FALSE(parse_method("sarsa"));
  auto list = parse_methods("irl-pbrs, improved,irl-pbrs");
  ASSERT_TRUE(list);
  EXPECT_EQ(*list, (std::vector<Method>{Method::IrlPbrs, Method::Improved}));  // once each, in order
  auto bad = parse_methods("irl-pbrs,foo");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "unknown method 'foo' (expected irl-pbrs, irl-fb, irl-fbws or improved)");
}

TEST(Hyperparameters, ValidateSaysWhichValueIsOutOfRange) {
  EXPECT_EQ(refusal({}), "");
  Hyperparameters h;
  h.omega = 0.4;
  EXPECT_EQ(refusal(h), "omega must be in [0.5, 1] (alpha = 1/n^omega), got 0.4");
  h = {};
  h.omega = 1.0;
  EXPECT_EQ(refusal(h), "");  // the bounds are allowed
  h.omega = 0.5;
  EXPECT_EQ(refusal(h), "");
  h = {};
  h.gamma = 0.0;
  EXPECT_EQ(refusal(h), "gamma must be in (0, 1], got 0");
  h = {};
  h.epsilon = -0.1;
  EXPECT_EQ(refusal(h), "epsilon must be in [0, 1], got -0.1");
  h = {};
  h.weight = 0.0;
  EXPECT_EQ(refusal(h), "the constraint weight w must be positive and finite, got 0");
  h = {};
  h.feedback = -1.0;
  EXPECT_EQ(refusal(h), "the feedback penalty must be positive and finite, got -1");
  h = {};
  h.step_cap = 100'000'001U;
  EXPECT_EQ(refusal(h), "the step cap must be at most 100000000, got 100000001");
}

}  // namespace
}  // namespace heed::learn
