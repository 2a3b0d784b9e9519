// The REPL's session behind the facade another front end uses (repl/live_session.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "repl/live_session.hpp"

namespace heed::repl {
namespace {

std::unique_ptr<LiveSession> cranfield() {
  ReplOptions o;
  auto s = LiveSession::create(o, {});
  EXPECT_TRUE(s.has_value()) << (s ? "" : s.error().message);
  return std::move(s).value();
}

TEST(LiveSession, ARemoteUserMayNotTouchFilesOrQuit) {
  EXPECT_NE(LiveSession::remote_refusal(":save monday.heed"), "");
  EXPECT_NE(LiveSession::remote_refusal("  :load /etc/passwd"), "");
  EXPECT_NE(LiveSession::remote_refusal(":graph /tmp/g.svg"), "");
  EXPECT_NE(LiveSession::remote_refusal(":quit"), "");
  EXPECT_NE(LiveSession::remote_refusal(":q"), "");
  EXPECT_NE(LiveSession::remote_refusal(":exit"), "");
  EXPECT_EQ(LiveSession::remote_refusal(":graph"), "");  // the text graph writes nothing
  EXPECT_EQ(LiveSession::remote_refusal(":plan"), "");
  EXPECT_EQ(LiveSession::remote_refusal(":forget 2"), "");
  EXPECT_EQ(LiveSession::remote_refusal(":plna"), "");  // the session refuses it, with a suggestion
  EXPECT_EQ(LiveSession::remote_refusal("save the shaft for last"), "");
  EXPECT_EQ(LiveSession::remote_refusal(""), "");
}

TEST(LiveSession, ARefusedLineChangesNothing) {
  const auto file = std::filesystem::temp_directory_path() / "heed-live-session-refused.heed";
  std::filesystem::remove(file);
  auto s = cranfield();
  ASSERT_TRUE(s->handle_line("Start with one yellow block").ok);
  const auto before = s->knowledge_view();
  const auto r = s->handle_line(":save " + file.string());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.json.value("refused", false));
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_EQ(s->knowledge_view(), before);
}

TEST(LiveSession, TheViewsSayWhatTheReplSays) {
  auto s = cranfield();
  const auto a = s->assembly_view();
  EXPECT_EQ(a["name"], "cranfield");
  ASSERT_EQ(a["parts"].size(), 9u);
  EXPECT_EQ(a["parts"][0]["id"], "plate1");
  EXPECT_EQ(a["parts"][0]["colour"], "yellow");
  EXPECT_EQ(a["physical"].size(), 3u + 8u + 8u - 1u);  // first, last (plate1 -> plate2 once) and three pairs
  EXPECT_GE(a["examples"].size(), 3u);

  EXPECT_EQ(s->knowledge_view()["advice"].size(), 0u);
  EXPECT_EQ(s->knowledge_view()["sequences"], 362880);  // 9!: no advice yet
  const auto r = s->handle_line("Start with one yellow block");
  ASSERT_TRUE(r.ok) << r.text;
  EXPECT_EQ(r.json["advice_id"], 1);
  const auto k = s->knowledge_view();
  ASSERT_EQ(k["advice"].size(), 1u);
  EXPECT_EQ(k["advice"][0]["sentence"], "Start with one yellow block");
  EXPECT_EQ(k["sequences"], 40320);  // 8!
  EXPECT_EQ(k["sequences_text"], "sequences left: 40320 (840 of them physically possible)");
  EXPECT_EQ(k["part_constraints"], 8);

  const auto t = s->trainer_view();
  EXPECT_TRUE(t["state"] == "ready" || t["state"] == "adapting") << t.dump();
  EXPECT_EQ(t["plan"]["parts"].size(), t["plan"]["complete"] ? 9u : t["plan"]["parts"].size());
  EXPECT_EQ(t["failure"], "");

  const std::string advice_only = s->graph_dot(false);
  EXPECT_NE(advice_only.find("\"plate1\" -> \"plate2\";"), std::string::npos) << advice_only;
  EXPECT_EQ(advice_only.find("dashed"), std::string::npos);
  const std::string with_physics = s->graph_dot(true);
  EXPECT_NE(with_physics.find("\"shaft\" -> \"lever\" [style=dashed"), std::string::npos) << with_physics;

  // Undo through the same lines as the REPL's.
  ASSERT_TRUE(s->handle_line(":undo").ok);
  EXPECT_EQ(s->knowledge_view()["advice"][0]["retracted"], true);
  EXPECT_EQ(s->knowledge_view()["part_constraints"], 0);
}

}  // namespace
}  // namespace heed::repl
