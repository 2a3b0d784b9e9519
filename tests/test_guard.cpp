// The rules a request to heed serve must pass (src/serve/guard.hpp), without a network.
#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "serve/guard.hpp"

namespace heed::serve {
namespace {

TEST(Guard, LoopbackAndWildcardHosts) {
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("127.1.2.3"));
  EXPECT_TRUE(is_loopback_host("::1"));
  EXPECT_TRUE(is_loopback_host("LocalHost"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("192.168.1.5"));
  EXPECT_FALSE(is_loopback_host("128.0.0.1"));
  EXPECT_FALSE(is_loopback_host("localhost.evil.example"));
  EXPECT_TRUE(is_wildcard_host("0.0.0.0"));
  EXPECT_TRUE(is_wildcard_host("::"));
  EXPECT_FALSE(is_wildcard_host("127.0.0.1"));
}

TEST(Guard, WithoutATokenOnlyLoopbackNamesOfThisPortAreHosts) {
  const Binding b{"127.0.0.1", 8080, ""};
  EXPECT_EQ(check_host("127.0.0.1:8080", b), "");
  EXPECT_EQ(check_host("localhost:8080", b), "");
  EXPECT_EQ(check_host("LOCALHOST:8080", b), "");
  EXPECT_EQ(check_host("[::1]:8080", b), "");
  EXPECT_EQ(check_host("localhost", b), "");
  // DNS rebinding: a page of evil.example whose name now resolves to 127.0.0.1.
  EXPECT_NE(check_host("evil.example:8080", b), "");
  EXPECT_NE(check_host("127.0.0.1:8081", b), "");
  EXPECT_NE(check_host("", b), "");
  EXPECT_NE(check_host("127.0.0.1:", b), "");
  EXPECT_NE(check_host("127.0.0.1:99999", b), "");
  EXPECT_NE(check_host("a b", b), "");
  EXPECT_NE(check_host("[::1", b), "");
  EXPECT_EQ(check_host("127.0.0.2:8080", Binding{"127.0.0.2", 8080, ""}), "");
}

TEST(Guard, WithATokenTheBoundNameOrAnyOnAWildcard) {
  const Binding named{"192.168.1.5", 9000, "t"};
  EXPECT_EQ(check_host("192.168.1.5:9000", named), "");
  EXPECT_EQ(check_host("localhost:9000", named), "");
  EXPECT_NE(check_host("evil.example:9000", named), "");
  const Binding all{"0.0.0.0", 9000, "t"};
  EXPECT_EQ(check_host("workshop-pc.local:9000", all), "");
  EXPECT_NE(check_host("workshop-pc.local:9001", all), "");
}

TEST(Guard, OnlyThePagesOwnOriginMaySend) {
  EXPECT_EQ(check_origin("", "", "127.0.0.1:8080"), "");  // not from a page (curl, a script)
  EXPECT_EQ(check_origin("http://127.0.0.1:8080", "same-origin", "127.0.0.1:8080"), "");
  EXPECT_EQ(check_origin("http://LOCALHOST:8080", "", "localhost:8080"), "");
  EXPECT_EQ(check_origin("", "none", "127.0.0.1:8080"), "");  // typed into the address bar
  EXPECT_NE(check_origin("http://evil.example", "cross-site", "127.0.0.1:8080"), "");
  EXPECT_NE(check_origin("http://evil.example", "", "127.0.0.1:8080"), "");
  EXPECT_NE(check_origin("http://127.0.0.1:3000", "same-site", "127.0.0.1:8080"), "");
  EXPECT_NE(check_origin("http://127.0.0.1:3000", "", "127.0.0.1:8080"), "");
  EXPECT_NE(check_origin("null", "", "127.0.0.1:8080"), "");
  EXPECT_NE(check_origin("https://127.0.0.1:8080", "", "127.0.0.1:8080"), "");
  EXPECT_NE(check_origin("", "cross-site", "127.0.0.1:8080"), "");  // an <img> or <script> of another site
}

TEST(Guard, TokensCookiesAndBearers) {
  EXPECT_TRUE(tokens_equal("abc", "abc"));
  EXPECT_FALSE(tokens_equal("abc", "abd"));
  EXPECT_FALSE(tokens_equal("abc", "abcd"));
  EXPECT_FALSE(tokens_equal("", "a"));
  std::set<std::string> seen;
  for (int i = 0; i < 20; ++i) {
    const auto t = new_token();
    ASSERT_TRUE(t.has_value());
    ASSERT_EQ(t->size(), 48u);
    EXPECT_EQ(t->find_first_not_of("0123456789abcdef"), std::string::npos);
    seen.insert(*t);
  }
  EXPECT_EQ(seen.size(), 20u);
  EXPECT_EQ(cookie_value("a=1; heed_token_8080=xyz; b=2", "heed_token_8080"), "xyz");
  EXPECT_EQ(cookie_value("heed_token_8080=xyz", "heed_token_8080"), "xyz");
  EXPECT_EQ(cookie_value("heed_token_8081=xyz", "heed_token_8080"), "");
  EXPECT_EQ(cookie_value("", "heed_token_8080"), "");
  EXPECT_EQ(bearer_token("Bearer abc"), "abc");
  EXPECT_EQ(bearer_token("bearer abc"), "abc");
  EXPECT_EQ(bearer_token("Basic abc"), "");
  EXPECT_EQ(bearer_token("Bearer "), "");
}

TEST(Guard, TheRateLimiterAllowsABurstThenTheRate) {
  RateLimiter limiter(2.0);  // 2 a second; bursts of max(10, 2 * kBurstSeconds) = 10
  const auto t0 = RateLimiter::Clock::time_point{} + std::chrono::hours(1);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(limiter.take("a", t0)) << i;
  double retry = 0;
  EXPECT_FALSE(limiter.take("a", t0, &retry));
  EXPECT_DOUBLE_EQ(retry, 0.5);
  EXPECT_TRUE(limiter.take("b", t0));  // another client has its own bucket
  EXPECT_FALSE(limiter.take("a", t0 + std::chrono::milliseconds(400)));
  EXPECT_TRUE(limiter.take("a", t0 + std::chrono::milliseconds(900)));
  EXPECT_FALSE(limiter.take("a", t0 + std::chrono::milliseconds(900)));
  // A long pause refills the bucket up to the burst, not beyond.
  const auto later = t0 + std::chrono::hours(1);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(limiter.take("a", later)) << i;
  EXPECT_FALSE(limiter.take("a", later));
  // A clock that goes back does not add tokens.
  EXPECT_FALSE(limiter.take("a", t0));
}

}  // namespace
}  // namespace heed::serve

namespace heed::serve {
namespace {

// The printed link lets one browser in: its first use gives a session value and a fresh
// link; the used link, and a session value past its lifetime, are refused.
TEST(Guard, TheLinkIsUsedOnceAndSessionsExpire) {
  const std::string first(48, 'a');
  Sessions sessions(first);
  const auto t0 = Sessions::Clock::now();
  EXPECT_FALSE(sessions.exchange(std::string(48, 'b'), t0).has_value());
  const auto ex = sessions.exchange(first, t0);
  ASSERT_TRUE(ex.has_value());
  EXPECT_EQ(ex->session.size(), 48u);
  EXPECT_NE(ex->new_link, first);
  EXPECT_EQ(sessions.link(), ex->new_link);
  EXPECT_FALSE(sessions.exchange(first, t0).has_value()) << "a used link";
  EXPECT_TRUE(sessions.valid(ex->session, t0 + Sessions::kLifetime - std::chrono::seconds(1)));
  EXPECT_FALSE(sessions.valid(ex->session, t0 + Sessions::kLifetime)) << "an expired session";
  EXPECT_FALSE(sessions.valid(ex->new_link, t0)) << "a link is not a session value";
  EXPECT_FALSE(sessions.valid("", t0));
  // The second browser, with the fresh link: both are in.
  const auto second = sessions.exchange(ex->new_link, t0);
  ASSERT_TRUE(second.has_value());
  EXPECT_TRUE(sessions.valid(second->session, t0) && sessions.valid(ex->session, t0));
}

TEST(Guard, AtMostSoManySessionsAreKept) {
  Sessions sessions(std::string(48, 'a'));
  const auto t0 = Sessions::Clock::now();
  std::vector<std::string> values;
  for (std::size_t i = 0; i <= Sessions::kMaxSessions; ++i) values.push_back(sessions.exchange(sessions.link(), t0)->session);
  EXPECT_FALSE(sessions.valid(values.front(), t0)) << "the oldest is pushed out";
  EXPECT_TRUE(sessions.valid(values.back(), t0));
}

}  // namespace
}  // namespace heed::serve
