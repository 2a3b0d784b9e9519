// Every file heed reads whole is read within its limit (issue 25, item 5): /dev/zero and
// /dev/urandom were read until memory ran out (9.7 GB after 78 s), a file of any size into
// memory. Character devices are refused as --db refuses them; pipes (/dev/stdin) still work.
#include "heed/input_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "heed/assembly.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

constexpr InputKind kTiny{"a tiny file", "the tiny file", "tiny files", 10};

std::string read_error(const std::string& path, const InputKind& kind) {
  auto r = read_input_file(path, kind);
  return r ? "read " + std::to_string(r->size()) + " bytes" : format_as(r.error());
}

TEST(InputFile, AFileIsReadUpToItsLimitAndRefusedBeyond) {
  test::TempDir dir;
  std::ofstream(dir.file("ten")) << "0123456789";
  std::ofstream(dir.file("eleven")) << "0123456789a";
  EXPECT_EQ(read_error(dir.file("ten"), kTiny), "read 10 bytes");
  EXPECT_EQ(read_error(dir.file("eleven"), kTiny), dir.file("eleven") + ": larger than the 10-byte limit for tiny files");
  EXPECT_EQ(too_large(kAssemblyFile), "larger than the 16 MiB limit for assembly files");
  EXPECT_EQ(too_large(kSessionFile), "larger than the 4096 MiB limit for session files");
  EXPECT_EQ(read_error(dir.file("none"), kTranscriptFile),
            dir.file("none") + ": cannot open the transcript: No such file or directory");
  EXPECT_EQ(read_error(dir.path(), kTranscriptFile), dir.path() + ": is a directory, not a transcript");
}

TEST(InputFile, CharacterDevicesAreRefusedWithoutReadingThem) {
  for (const char* dev : {"/dev/zero", "/dev/urandom", "/dev/null"})
    EXPECT_EQ(read_error(dev, kAssemblyFile),
              fmt::format("{}: is a character device (a terminal, or a device such as /dev/zero), not an assembly file: "
                          "give a file, or pipe it in",
                          dev));
}

/// A pipe whose writer writes `total` bytes (or until the reader goes), read as /dev/fd/N.
struct Pipe {
  int fds[2] = {-1, -1};
  std::thread writer;
  explicit Pipe(std::size_t total) {
    EXPECT_EQ(::pipe2(fds, O_CLOEXEC), 0);
    ::signal(SIGPIPE, SIG_IGN);
    writer = std::thread([this, total] {
      const std::string chunk(4096, '#');
      for (std::size_t sent = 0; sent < total;) {
        const ssize_t n = ::write(fds[1], chunk.data(), std::min(chunk.size(), total - sent));
        if (n <= 0) break;  // the reader closed its end
        sent += static_cast<std::size_t>(n);
      }
      ::close(fds[1]);
    });
  }
  std::string path() const { return "/dev/fd/" + std::to_string(fds[0]); }
  ~Pipe() {
    ::close(fds[0]);  // a writer still writing gets EPIPE
    writer.join();
  }
};

TEST(InputFile, APipeIsReadAndAnEndlessOneStopsAtTheLimit) {
  {
    Pipe p(10);
    EXPECT_EQ(read_error(p.path(), kTiny), "read 10 bytes");
  }
  {
    Pipe p(11);
    EXPECT_EQ(read_error(p.path(), kTiny), p.path() + ": larger than the 10-byte limit for tiny files");
  }
  {
    Pipe endless(SIZE_MAX);
    EXPECT_EQ(read_error(endless.path(), kAssemblyFile), endless.path() + ": larger than the 16 MiB limit for assembly files");
  }
}

TEST(InputFile, ANamedPipeWithoutAWriterIsEmptyNotAHang) {
  test::TempDir dir;
  const auto fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_error(fifo, kTiny), "read 0 bytes");
}

TEST(InputFile, AnAssemblyTextBeyondTheLimitIsRefusedWhereverItComesFrom) {
  // parse_assembly checks the size itself: a session file's stored assembly is such a text.
  const std::string big = "#" + std::string(kAssemblyFile.limit, 'x') + "\n";
  auto a = parse_assembly(big, "stored");
  ASSERT_FALSE(a);
  EXPECT_EQ(format_as(a.error()), "stored: larger than the 16 MiB limit for assembly files");
}

}  // namespace
}  // namespace heed
