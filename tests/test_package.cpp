// The Debian package (docs/design.md, "Install"): CPack, as scripts/package runs it, on this
// build tree into a temporary directory; the .deb read back with dpkg-deb. It holds the
// binary, the man pages, the completion, the unit and the shipped data under /usr, and its
// Depends are exactly what dpkg-shlibdeps reads from the packaged binary. One ctest of its
// own, Package.Deb (label package): 6 s alone, 21 s beside the suite at -j2; not in the
// sanitizer trees.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace heed::test {
namespace {

namespace fs = std::filesystem;

std::string without_trailing_blanks(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

/// The paths dpkg-deb -c lists ("./usr/bin/heed"), files and directories, each owned by root.
std::set<std::string> deb_paths(const std::string& deb) {
  const RunResult r = run_program({"dpkg-deb", "-c", deb});
  EXPECT_EQ(r.status, 0) << r.err;
  std::set<std::string> out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(" ./");
    if (at == std::string::npos) continue;
    EXPECT_NE(line.find(" root/root "), std::string::npos) << line;  // owned by root once installed
    std::string path = line.substr(at + 1);
    if (const auto arrow = path.find(" -> "); arrow != std::string::npos) path.resize(arrow);  // a symbolic link
    out.insert(path);
  }
  return out;
}

std::string deb_field(const std::string& deb, const std::string& field) {
  const RunResult r = run_program({"dpkg-deb", "-f", deb, field});
  EXPECT_EQ(r.status, 0) << r.err;
  return without_trailing_blanks(r.out);
}

TEST(Package, DebHoldsEverythingAndItsDependsComeFromShlibdeps) {
  TempDir dir;
  RunOptions slow;
  slow.timeout_s = 280;
  const RunResult cpack =
      run_program({cpack_program(), "--config", build_path("CPackConfig.cmake"), "-B", dir.file("out")}, slow);
  ASSERT_EQ(cpack.status, 0) << cpack.out << cpack.err;
  const RunResult arch = run_program({"dpkg", "--print-architecture"});
  ASSERT_EQ(arch.status, 0);
  const RunResult version = run_heed({"--version"});
  const std::string v = version.out.substr(5, version.out.find(' ', 5) - 5);  // "heed 0.1.0 (commit ...)"
  const std::string deb = dir.file("out/heed_" + v + "_" + without_trailing_blanks(arch.out) + ".deb");
  ASSERT_TRUE(fs::exists(deb)) << cpack.out;

  EXPECT_EQ(deb_field(deb, "Package"), "heed");
  EXPECT_EQ(deb_field(deb, "Version"), v);
  EXPECT_EQ(deb_field(deb, "Recommends"), "graphviz, gnuplot-nox | gnuplot");
  const std::set<std::string> paths = deb_paths(deb);
  std::vector<std::string> want{"./usr/bin/heed", "./usr/share/man/man1/heed.1.gz", "./usr/share/man/man5/heed-assembly.5.gz",
                                "./usr/share/bash-completion/completions/heed", "./usr/lib/systemd/system/heed.service",
                                "./usr/share/heed/transcripts/cranfield-participant2.txt", "./usr/share/doc/heed/README.md"};
  for (const auto& sub : heed_subcommands()) want.push_back("./usr/share/man/man1/heed-" + sub + ".1.gz");
  for (const auto& name : builtin_assembly_names()) want.push_back("./usr/share/heed/assemblies/" + name + ".toml");
  for (const auto& p : want) EXPECT_TRUE(paths.contains(p)) << p;
  for (const auto& p : paths) EXPECT_TRUE(p.starts_with("./usr/")) << p << " is outside /usr";

  // Depends: what dpkg-shlibdeps reads from the packaged binary, exactly (none typed by hand).
  const std::string root = dir.file("root");
  ASSERT_EQ(run_program({"dpkg-deb", "-x", deb, root}).status, 0);
  fs::create_directories(dir.file("debian"));
  std::ofstream(dir.file("debian/control")) << "Source: heed\n\nPackage: heed\nArchitecture: any\n";
  RunOptions in_dir;
  in_dir.cwd = dir.path();
  const RunResult shlibdeps = run_program({"dpkg-shlibdeps", "-O", "root/usr/bin/heed"}, in_dir);
  ASSERT_EQ(shlibdeps.status, 0) << shlibdeps.err;
  ASSERT_TRUE(shlibdeps.out.starts_with("shlibs:Depends=")) << shlibdeps.out;
  const std::string depends = deb_field(deb, "Depends");
  EXPECT_EQ(depends, without_trailing_blanks(shlibdeps.out.substr(15)));
  for (const char* lib : {"libc6 (>= ", "libstdc++6 (>= ", "libsqlite3-0 (>= ", "libreadline8 (>= "})
    EXPECT_NE(depends.find(lib), std::string::npos) << lib << " in " << depends;

  // The packaged unit names the packaged binary; the packaged heed runs and is stripped.
  EXPECT_NE(read_file(root + "/usr/lib/systemd/system/heed.service")
                .find("\nExecStart=/usr/bin/heed serve --db /var/lib/heed/session.heed\n"),
            std::string::npos);
  const RunResult packaged = run_program({root + "/usr/bin/heed", "--version"});
  EXPECT_EQ(packaged.out, version.out);
  const RunResult file = run_program({"file", "-b", root + "/usr/bin/heed"});
  EXPECT_NE(file.out.find(", stripped"), std::string::npos) << file.out;
}

}  // namespace
}  // namespace heed::test
