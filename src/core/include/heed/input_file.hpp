#pragma once
// Every file heed reads whole (an assembly, a transcript, a file of sentences) is read here:
// within a documented limit (docs/design.md, "Input limits"), with at most limit + 1 bytes in
// memory, so that /dev/zero, /dev/urandom or a file of gigabytes is refused in bounded memory
// and time instead of being read until memory runs out.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "heed/diagnostic.hpp"

namespace heed {

inline constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20;

/// A kind of file heed reads, the words its messages use, and its size limit.
struct InputKind {
  std::string_view a;       ///< "an assembly file"
  std::string_view the;     ///< "the assembly file"
  std::string_view plural;  ///< "assembly files"
  std::uintmax_t limit;     ///< the most bytes heed reads
};

/// Assembly files (and an assembly stored in a session file, which parse_assembly checks).
inline constexpr InputKind kAssemblyFile{"an assembly file", "the assembly file", "assembly files", 16 * kMiB};
/// Transcripts (heed replay, heed bench --transcript): lines of "EPISODE: sentence".
inline constexpr InputKind kTranscriptFile{"a transcript", "the transcript", "transcripts", 16 * kMiB};
/// Demonstration files (heed demo): one sequence of part ids a line, as a cell logs them.
inline constexpr InputKind kDemonstrationFile{"a demonstration file", "the demonstration file", "demonstration files",
                                              16 * kMiB};
/// Session files (--db, :load, heed plan, heed export), checked before SQLite opens them; SQLite
/// reads pages as it needs them, so this bounds the file, not what is held in memory.
inline constexpr InputKind kSessionFile{"a session file", "the session file", "session files", 4096 * kMiB};

/// Why `path` is not something heed reads as a file of `kind`, or nothing. A regular file is
/// read; with `streams`, a pipe (a FIFO: /dev/stdin on a pipe, a named pipe) or a socket too.
/// Directories, character devices (a terminal, /dev/zero, /dev/urandom) and block devices
/// are refused: "is a character device (...), not an assembly file". A missing file is not
/// refused here (opening it says so).
std::optional<std::string> refused_file_kind(const std::string& path, const InputKind& kind, bool streams);

/// "larger than the 16 MiB limit for assembly files".
std::string too_large(const InputKind& kind);

/// The whole of `path`, read in pieces, stopping at limit + 1 bytes: a regular file, a pipe or
/// a socket (refused_file_kind with streams). Errors name the file: "F: larger than the 16 MiB
/// limit for assembly files", "F: is a character device (...)", "F: cannot open the
/// transcript: No such file or directory".
Expected<std::string> read_input_file(const std::string& path, const InputKind& kind);

/// The longest line heed reads from standard input (the REPL piped, heed translate): a
/// sentence is a few dozen bytes; 64 KiB is far beyond any.
inline constexpr std::size_t kMaxLineBytes = std::size_t{64} << 10;
/// How far past that limit an end of line is looked for (the bytes are skipped, not kept).
inline constexpr std::size_t kMaxSkipBytes = std::size_t{16} << 20;
enum class LineRead : std::uint8_t {
  Line,     ///< a line, without its '\n'
  End,      ///< the end of input
  TooLong,  ///< a line longer than the limit: skipped to its end of line, which was found
  Endless,  ///< no end of line within kMaxSkipBytes (/dev/zero): nothing more is read
};
/// The next line of `in`, holding at most `limit` bytes in memory and reading at most
/// `limit` + kMaxSkipBytes bytes for it.
LineRead read_line(std::istream& in, std::string& line, std::size_t limit = kMaxLineBytes);
/// "this line is longer than 65536 bytes (one sentence per line)", and for an endless one
/// "...: no end of line within 16 MiB, nothing after it was read".
std::string line_too_long(bool endless, std::size_t limit = kMaxLineBytes);

}  // namespace heed
