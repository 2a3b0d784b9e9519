#include "heed/input_file.hpp"

#include <istream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

namespace heed {
namespace {

std::optional<std::string> refused_mode(mode_t mode, const InputKind& kind, bool streams) {
  if (S_ISREG(mode)) return std::nullopt;
  if (streams && (S_ISFIFO(mode) || S_ISSOCK(mode))) return std::nullopt;
  if (S_ISDIR(mode)) return fmt::format("is a directory, not {}", kind.a);
  if (S_ISCHR(mode))
    return fmt::format("is a character device (a terminal, or a device such as /dev/zero), not {}{}", kind.a,
                       streams ? ": give a file, or pipe it in" : "");
  if (S_ISBLK(mode)) return fmt::format("is a block device, not {}", kind.a);
  if (S_ISFIFO(mode)) return fmt::format("is a pipe, not {}", kind.a);
  if (S_ISSOCK(mode)) return fmt::format("is a socket, not {}", kind.a);
  return fmt::format("is not a regular file, not {}", kind.a);
}

/// Closes the descriptor on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<std::string> refused_file_kind(const std::string& path, const InputKind& kind, bool streams) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return refused_mode(st.st_mode, kind, streams);
}

std::string too_large(const InputKind& kind) {
  if (kind.limit % kMiB == 0) return fmt::format("larger than the {} MiB limit for {}", kind.limit / kMiB, kind.plural);
  return fmt::format("larger than the {}-byte limit for {}", kind.limit, kind.plural);
}

Expected<std::string> read_input_file(const std::string& path, const InputKind& kind) {
  auto fail = [&](std::string message) { return Diagnostic{path, 0, 0, std::move(message)}; };
  // Judged before opening (opening some devices does something) and again on what was opened.
  if (auto why = refused_file_kind(path, kind, true)) return fail(*why);
  Fd f;
  // O_NONBLOCK: opening a named pipe without a writer must not wait for one.
  f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (f.fd < 0) return fail(fmt::format("cannot open {}: {}", kind.the, std::strerror(errno)));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) return fail(fmt::format("cannot read {}: {}", kind.the, std::strerror(errno)));
  if (auto why = refused_mode(st.st_mode, kind, true)) return fail(*why);
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > kind.limit) return fail(too_large(kind));
  const int flags = ::fcntl(f.fd, F_GETFL);
  if (flags < 0 || ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
    return fail(fmt::format("cannot read {}: {}", kind.the, std::strerror(errno)));
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(f.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(fmt::format("cannot read {}: {}", kind.the, std::strerror(errno)));
    if (n == 0) break;
    // Stops at limit + 1 bytes: what is held never passes the limit by more than one read.
    if (text.size() + static_cast<std::size_t>(n) > kind.limit) return fail(too_large(kind));
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

LineRead read_line(std::istream& in, std::string& line, std::size_t limit) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  if (buf == nullptr || !in.good()) return LineRead::End;
  constexpr int kEof = std::char_traits<char>::eof();
  for (;;) {
    const int c = buf->sbumpc();
    if (c == kEof) {
      in.setstate(std::ios::eofbit);
      return line.empty() ? LineRead::End : LineRead::Line;  // a last line without '\n' counts
    }
    if (c == '\n') return LineRead::Line;
    if (line.size() == limit) break;
    line.push_back(static_cast<char>(c));
  }
  // Too long: skip to its end of line, within a bound (what is skipped is not kept).
  for (std::size_t skipped = 0; skipped < kMaxSkipBytes; ++skipped) {
    const int c = buf->sbumpc();
    if (c == kEof) {
      in.setstate(std::ios::eofbit);
      return LineRead::TooLong;
    }
    if (c == '\n') return LineRead::TooLong;
  }
  return LineRead::Endless;
}

std::string line_too_long(bool endless, std::size_t limit) {
  return fmt::format("this line is longer than {} bytes{}", limit,
                     endless ? fmt::format(" and has no end of line within {} MiB: nothing after it was read",
                                           kMaxSkipBytes >> 20)
                             : std::string(": give one sentence per line"));
}

}  // namespace heed
