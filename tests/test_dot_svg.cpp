// Graphviz dot run safely (src/serve/dot_svg.hpp): no shell, a deadline, a cap on its output.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "serve/dot_svg.hpp"

namespace heed::serve {
namespace {

class DotSvg : public ::testing::Test {
 protected:
  // heed serve ignores SIGPIPE (a dot that stops reading must not end the server): so here.
  void SetUp() override { old_ = std::signal(SIGPIPE, SIG_IGN); }
  void TearDown() override { std::signal(SIGPIPE, old_); }
  void (*old_)(int) = nullptr;
};

TEST_F(DotSvg, DrawsAGraph) {
  auto svg = render_svg("digraph g { \"plate1\" -> \"shaft\"; }\n");
  ASSERT_TRUE(svg.has_value()) << svg.error().message;
  EXPECT_NE(svg->find("<svg"), std::string::npos);
  EXPECT_NE(svg->find("plate1"), std::string::npos);
  EXPECT_NE(svg->find("shaft"), std::string::npos);
}

TEST_F(DotSvg, TheTextIsNeverAShellCommand) {
  // Quotes and $( ) in a label are DOT text, not a command: no file appears.
  auto svg = render_svg("digraph g { a [label=\"'$(touch /tmp/heed-dot-svg-pwned)'\"]; }\n");
  ASSERT_TRUE(svg.has_value()) << svg.error().message;
  EXPECT_NE(svg->find("$(touch"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists("/tmp/heed-dot-svg-pwned"));
}

TEST_F(DotSvg, BadDotIsAnErrorWithDotsMessage) {
  auto svg = render_svg("digraph g { a -> ; }\n");
  ASSERT_FALSE(svg.has_value());
  EXPECT_NE(svg.error().message.find("Graphviz dot failed"), std::string::npos) << svg.error().message;
}

TEST_F(DotSvg, OutputBeyondTheCapIsRefused) {
  DotLimits tiny;
  tiny.max_output = 100;
  auto svg = render_svg("digraph g { a -> b; b -> c; }\n", tiny);
  ASSERT_FALSE(svg.has_value());
  EXPECT_NE(svg.error().message.find("more than 100 bytes"), std::string::npos) << svg.error().message;
}

TEST_F(DotSvg, APassedDeadlineStopsDot) {
  DotLimits none;
  none.deadline = std::chrono::milliseconds(0);
  auto svg = render_svg("digraph g { a -> b; }\n", none);
  ASSERT_FALSE(svg.has_value());
  EXPECT_NE(svg.error().message.find("took longer than 0 ms"), std::string::npos) << svg.error().message;
}

}  // namespace
}  // namespace heed::serve
