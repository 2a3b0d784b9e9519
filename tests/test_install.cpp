// Installing heed (docs/design.md, "Install"): `cmake --install build --prefix /usr/local`
// into a temporary DESTDIR holds every file of issue 24 and nothing else, refers to nothing
// of the build tree, and the installed heed runs from another directory with its data; its
// version is the one in CMakeLists.txt; every subcommand's man page lists every option of its
// --help; the bash completion offers each subcommand, option and value.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace heed::test {
namespace {

namespace fs = std::filesystem;

const std::string kInstallPrefix = "/usr/local";

/// An install of the build tree into a fresh DESTDIR, as a packager runs it.
class Install : public ::testing::Test {
 protected:
  void SetUp() override {
    RunOptions options;
    options.env = {{"DESTDIR", dest_.path()}};
    options.timeout_s = 300;
    const RunResult r = run_program({cmake_program(), "--install", build_path(""), "--prefix", kInstallPrefix}, options);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
  }
  /// DESTDIR + PREFIX + `relative`.
  std::string installed(const std::string& relative) const { return dest_.path() + kInstallPrefix + "/" + relative; }
  /// Runs the installed heed in directory `cwd`.
  RunResult heed(const std::vector<std::string>& args, const std::string& cwd) const {
    std::vector<std::string> argv{installed("bin/heed")};
    argv.insert(argv.end(), args.begin(), args.end());
    RunOptions options;
    options.cwd = cwd;
    return run_program(argv, options);
  }
  /// Every regular file under DESTDIR, relative to it ("usr/local/bin/heed").
  std::set<std::string> files() const {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dest_.path()))
      if (!e.is_directory()) out.insert(fs::relative(e.path(), dest_.path()).string());
    return out;
  }
  TempDir dest_;
  TempDir elsewhere_;  // a working directory with nothing of the checkout in it
};

/// The file names in a directory of the source tree that end in `suffix`.
std::vector<std::string> source_dir_files(const std::string& dir, const std::string& suffix = "") {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(source_path(dir)))
    if (e.is_regular_file() && e.path().filename().string().ends_with(suffix)) out.push_back(e.path().filename());
  return out;
}

std::string gunzipped(const std::string& path) {
  const RunResult r = run_program({"gzip", "-dc", path});
  EXPECT_EQ(r.status, 0) << path << ": " << r.err;
  return r.out;
}

/// A man page's text with the roff escapes help2man writes taken out: "\fB\-s\fR,\-\-seed".
std::string plain_roff(std::string s) {
  s = std::regex_replace(s, std::regex(R"(\\f[BIRP])"), "");
  s = std::regex_replace(s, std::regex(R"(\\[/,])"), "");
  return std::regex_replace(s, std::regex(R"(\\-)"), "-");
}

/// The option column of each option line of a --help ("-s,--seed UINT=1").
std::vector<std::string> help_option_lines(const std::string& help) {
  std::vector<std::string> out;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("  -")) {
      const auto end = line.find("   ", 2);
      out.push_back(line.substr(2, end == std::string::npos ? std::string::npos : end - 2));
    }
  return out;
}

/// Each option name of a --help ("-s", "--seed", ...).
std::vector<std::string> help_option_names(const std::string& help) {
  std::vector<std::string> out;
  for (const auto& line : help_option_lines(help)) {
    std::istringstream names(line.substr(0, line.find(' ')));
    for (std::string n; std::getline(names, n, ',');) out.push_back(n);
  }
  return out;
}

std::string project_version() {
  std::smatch m;
  const std::string cmake = read_file(source_path("CMakeLists.txt"));
  EXPECT_TRUE(std::regex_search(cmake, m, std::regex(R"(project\(heed VERSION ([0-9.]+))")));
  return m[1];
}

TEST_F(Install, HoldsEveryFileOfTheIssueAndNothingElse) {
  std::set<std::string> want;
  const std::string p = kInstallPrefix.substr(1) + "/";
  want.insert(p + "bin/heed");
  for (const auto& f : source_dir_files("assemblies", ".toml")) want.insert(p + "share/heed/assemblies/" + f);
  for (const auto& f : source_dir_files("assemblies/transcripts")) want.insert(p + "share/heed/transcripts/" + f);
  want.insert(p + "share/doc/heed/README.md");
  for (const auto& f : source_dir_files("docs")) want.insert(p + "share/doc/heed/" + f);
  want.insert(p + "share/man/man1/heed.1.gz");
  for (const auto& sub : heed_subcommands()) want.insert(p + "share/man/man1/heed-" + sub + ".1.gz");
  want.insert(p + "share/man/man5/heed-assembly.5.gz");
  want.insert(p + "share/bash-completion/completions/heed");
  want.insert(p + "lib/systemd/system/heed.service");
  EXPECT_EQ(files(), want);
  EXPECT_EQ(read_file(installed("share/heed/assemblies/cranfield.toml")), read_file(source_path("assemblies/cranfield.toml")));
  EXPECT_TRUE(fs::status(installed("bin/heed")).permissions() == (fs::perms::owner_all | fs::perms::group_read |
                                                                   fs::perms::group_exec | fs::perms::others_read |
                                                                   fs::perms::others_exec));
}

// The sanitizer trees (RelWithDebInfo -g1, instrumented) build a heed whose line tables and
// the sanitizers' own metadata of generated sources name the build tree; such a heed is never
// installed or shipped (the package is made from the release tree), so the check is the release
// tree's.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HEED_INSTRUMENTED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define HEED_INSTRUMENTED 1
#endif
#endif

TEST_F(Install, NothingInstalledRefersToTheBuildTree) {
#ifdef HEED_INSTRUMENTED
  GTEST_SKIP() << "an instrumented heed is never installed; the release tree checks this";
#endif
  const std::string build = fs::canonical(build_path("")).string();
  for (const auto& f : files()) {
    const std::string path = dest_.path() + "/" + f;
    const std::string text = f.ends_with(".gz") ? gunzipped(path) : read_file(path);
    EXPECT_EQ(text.find(build), std::string::npos) << f << " names the build tree " << build;
  }
}

TEST_F(Install, TheServiceRunsHeedServeAsItsOwnUserAndRestarts) {
  const std::string unit = read_file(installed("lib/systemd/system/heed.service"));
  EXPECT_NE(unit.find("\nExecStart=" + kInstallPrefix + "/bin/heed serve --db /var/lib/heed/session.heed\n"), std::string::npos) << unit;
  for (const char* line : {"\nDynamicUser=yes\n", "\nStateDirectory=heed\n", "\nRestart=on-failure\n",
                           "\nStandardOutput=journal\n", "\nWantedBy=multi-user.target\n"})
    EXPECT_NE(unit.find(line), std::string::npos) << line;
}

TEST_F(Install, RunsFromAnotherDirectoryAndFindsTheShippedDataByName) {
  const RunResult info = heed({"info", "--assembly", "gearbox", "--json"}, elsewhere_.path());
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["name"], "gearbox");
  // An assembly file dropped into share/heed/assemblies is found by its name, from anywhere.
  std::string text = read_file(source_path("assemblies/pyramid.toml"));
  text.replace(text.find("name = \"pyramid\""), 16, "name = \"stack\"");
  std::ofstream(installed("share/heed/assemblies/stack.toml")) << text;
  const RunResult stack = heed({"info", "--assembly", "stack", "--json"}, elsewhere_.path());
  ASSERT_EQ(stack.status, 0) << stack.err;
  EXPECT_EQ(nlohmann::json::parse(stack.out)["source"], installed("share/heed/assemblies/stack.toml"));
  // A shipped transcript, by its name.
  const RunResult replay =
      heed({"replay", "cranfield-participant2", "--runs", "1", "--episodes", "300", "--json"}, elsewhere_.path());
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_EQ(nlohmann::json::parse(replay.out)["transcript"], installed("share/heed/transcripts/cranfield-participant2.txt"));
  // A name found nowhere says where heed looked.
  const RunResult none = heed({"info", "--assembly", "nosuch"}, elsewhere_.path());
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("and not in " + installed("share/heed") + "/assemblies"), std::string::npos) << none.err;
}

TEST_F(Install, OnlyAPlainNameIsLookedUpInTheSharedData) {
  const std::string pyramid = read_file(source_path("assemblies/pyramid.toml"));
  std::ofstream(installed("share/heed/assemblies/.hidden.toml")) << pyramid;
  std::ofstream(installed("share/heed/outside.toml")) << pyramid;
  fs::create_directories(installed("share/heed/assemblies/sub"));
  std::ofstream(installed("share/heed/assemblies/sub/deep.toml")) << pyramid;
  for (const char* spec : {".hidden", "../outside", "sub/deep"}) {
    const RunResult r = heed({"info", "--assembly", spec}, elsewhere_.path());
    EXPECT_EQ(r.status, 2) << spec;
    EXPECT_EQ(r.err.find("heed: " + std::string(spec) + ": no such file, not a built-in assembly"), 0U) << r.err;
  }
  EXPECT_EQ(heed({"info", "--assembly", "pyramid.toml"}, elsewhere_.path()).status, 0) << "NAME.toml is a plain name";
}

TEST_F(Install, VersionIsTheOneInCMakeListsWithTheCommit) {
  const RunResult v = heed({"--version"}, elsewhere_.path());
  ASSERT_EQ(v.status, 0);
  std::smatch m;
  ASSERT_TRUE(std::regex_match(v.out, m, std::regex(R"(heed ([0-9.]+) \(commit ([0-9a-f]{12}(-dirty)?|unknown)\)\n)")))
      << v.out;
  EXPECT_EQ(m[1], project_version());
  const RunResult head = run_program({"git", "-C", source_path(""), "rev-parse", "--short=12", "HEAD"});
  if (head.status == 0) {
    EXPECT_EQ(m[2].str().substr(0, 12), head.out.substr(0, 12));
  }
  const RunResult info = heed({"info", "--json"}, elsewhere_.path());
  ASSERT_EQ(info.status, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["heed"]["version"], project_version());
  EXPECT_EQ(j["heed"]["commit"], m[2].str());
}

TEST_F(Install, EverySubcommandsManPageListsEveryOptionOfItsHelp) {
  std::vector<std::string> pages{""};
  for (const auto& sub : heed_subcommands()) pages.push_back(sub);
  for (const auto& sub : pages) {
    const std::string page = sub.empty() ? "heed" : "heed-" + sub;
    const std::string roff = plain_roff(gunzipped(installed("share/man/man1/" + page + ".1.gz")));
    const RunResult help = sub.empty() ? heed({"--help"}, elsewhere_.path()) : heed({sub, "--help"}, elsewhere_.path());
    ASSERT_EQ(help.status, 0);
    const auto options = help_option_lines(help.out);
    EXPECT_GE(options.size(), 2U) << page;
    for (const auto& option : options) EXPECT_NE(roff.find("\n" + option + "\n"), std::string::npos) << page << ": " << option;
    EXPECT_NE(roff.find("\n" + page + " - "), std::string::npos) << page << ": its NAME line";
    for (const char* hand_written : {"\n.SH EXAMPLES\n", "\n.SH FILES\n"})
      EXPECT_NE(roff.find(hand_written), std::string::npos) << page << ": " << hand_written;
  }
  const std::string format = gunzipped(installed("share/man/man5/heed-assembly.5.gz"));
  EXPECT_TRUE(format.starts_with(".TH HEED\\-ASSEMBLY \"5\" \"\" \"heed " + project_version() + "\"")) << format.substr(0, 80);
}

/// The completion bash offers for the command line `words` (the last is being completed),
/// with the installed heed first on PATH, in directory `cwd`.
class Completion : public Install {
 protected:
  std::vector<std::string> complete(const std::vector<std::string>& words, const std::string& cwd = "") {
    std::string script = "source " + shell_word(installed("share/bash-completion/completions/heed")) + "\nCOMP_WORDS=(";
    for (const auto& w : words) script += shell_word(w) + " ";
    script += ")\nCOMP_CWORD=" + std::to_string(words.size() - 1) + "\n_heed\nprintf '%s\\n' \"${COMPREPLY[@]}\"\n";
    RunOptions options;
    options.cwd = cwd.empty() ? elsewhere_.path() : cwd;
    options.env = {{"PATH", installed("bin") + ":/usr/bin:/bin"}};
    const RunResult r = run_program({"bash", "--norc", "--noprofile", "-c", script}, options);
    EXPECT_EQ(r.status, 0) << r.err;
    std::vector<std::string> out;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) out.push_back(line);
    std::sort(out.begin(), out.end());
    return out;
  }
  static std::string shell_word(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  }
  static std::vector<std::string> sorted(std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  }
};

TEST_F(Completion, OffersEverySubcommand) {
  EXPECT_EQ(complete({"heed", ""}), sorted(heed_subcommands()));
  EXPECT_EQ(complete({"heed", "--db", "x.heed", "se"}), std::vector<std::string>{"serve"});
}

TEST_F(Completion, OffersEveryOptionOfEachSubcommand) {
  for (const auto& sub : heed_subcommands()) {
    const RunResult help = run_heed({sub, "--help"});
    EXPECT_EQ(complete({"heed", sub, "-"}), sorted(help_option_names(help.out))) << sub;
  }
  EXPECT_EQ(complete({"heed", "-"}), sorted(help_option_names(run_heed({"--help"}).out)));
}

TEST_F(Completion, OffersTheMethodsAndTheAssemblies) {
  const std::vector<std::string> methods{"improved", "irl-fb", "irl-fbws", "irl-pbrs"};
  EXPECT_EQ(complete({"heed", "--method", ""}), methods);
  EXPECT_EQ(complete({"heed", "replay", "x.txt", "-m", "irl-fbw"}), std::vector<std::string>{"irl-fbws"});
  EXPECT_EQ(complete({"heed", "experiment", "--methods", "improved,irl-fbw"}), std::vector<std::string>{"improved,irl-fbws"});
  // --assembly: the built-in names, the shipped files' names (the same), and .toml files here.
  std::ofstream(elsewhere_.file("my-cell.toml")) << "";
  std::ofstream(elsewhere_.file("notes.txt")) << "";
  std::vector<std::string> want = builtin_assembly_names();
  want.push_back("my-cell.toml");
  EXPECT_EQ(complete({"heed", "serve", "--assembly", ""}), sorted(want));
  EXPECT_EQ(complete({"heed", "info", "-a", "gear"}), std::vector<std::string>{"gearbox"});
  EXPECT_EQ(complete({"heed", "--physics", ""}), (std::vector<std::string>{"known", "told"}));
  // replay: the shipped transcripts by name, and .txt files here.
  EXPECT_EQ(complete({"heed", "replay", ""}),
            (std::vector<std::string>{"cranfield-participant2", "cranfield-participant5", "notes.txt"}));
}

}  // namespace
}  // namespace heed::test
