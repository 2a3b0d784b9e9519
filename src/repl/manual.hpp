#pragma once
// The small advice manual that the paper's GUI showed, and the command list.
#include <string_view>

namespace heed::repl {

inline constexpr std::string_view kManual = R"(Tell the cobot what you know about the order of the parts, the way you would tell a
colleague. Refer to parts by colour, by name, or both: "the yellow faceplate", "red pegs",
"the shaft", "all blue parts", "one yellow block", "the other yellow block".

  Start with one yellow block.            End with the other faceplate.
  Place the red pegs before the spacer.   The lever goes after the shaft.
  Blue before green, then purple.         First the shaft, then the lever, and finally the spacer.
  Place all red, blue and white objects before the green, purple and yellow block.
  Don't place the lever before the spacer.
  Preferably put the spacer before the lever.   (soft advice: a lower weight)
  Always position before assembling.            (advice about the actions on a part)

Commands start with ':'
  :help             this text               :plan          the greedy plan, with its actions
  :status           training statistics     :advice        the accepted advice, numbered
  :undo             retract the last advice :forget N      retract advice N
  :why PART         what places PART there  :graph [FILE]  the precedence graph (FILE: .dot, .svg, .png)
  :count            sequences that remain   :pace N        N training episodes per second (0: full speed)
  :reset            forget all advice       :quit          leave (Ctrl-D too)
  :save FILE        copy the session (advice and learned values) into a new file
  :load FILE        replace the session by the one in FILE (same assembly)
Started with --db FILE, the session lives in FILE: advice is saved before it is answered,
the learned values every few seconds, and the next heed --db FILE goes on from there.
)";

}  // namespace heed::repl
