#pragma once
// The command list of :help. The advice part of :help, in the loaded assembly's own words,
// is built by help_text() (repl/examples.hpp).
#include <string_view>

namespace heed::repl {

inline constexpr std::string_view kCommandHelp = R"(Commands start with ':'
  :help             this text               :plan          the greedy plan, with its actions
  :status           training statistics     :advice        the accepted advice, numbered
  :undo [N]         retract the last advice :forget N      retract advice N
  :why PART         what places PART there  :graph [FILE]  the precedence graph (FILE: .dot, .svg, .png)
  :count            sequences that remain   :pace N        N training episodes per second (0: full speed)
  :reset            forget all advice       :quit          leave (Ctrl-D too)
  :save FILE        copy the session (advice and learned values) into a new file
  :load FILE        replace the session by the one in FILE (same assembly)
Started with --db FILE, the session lives in FILE: advice is saved before it is answered,
the learned values every few seconds, and the next heed --db FILE goes on from there.
)";

}  // namespace heed::repl
