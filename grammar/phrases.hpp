#pragma once
// The data of normalisation (grammar/normalise.cpp): contractions, verb forms, spelling
// variants, and the phrase rewrites that turn the way workers talk into the few canonical
// words the advice grammar reads. Data only, no code and no Spirit: to teach Heed a new way
// of saying something, add a line here and a sentence to tests/corpus/dev. docs/grammar.md
// explains each table.
#include <string_view>
#include <utility>

namespace heed::grammar::phrases {

/// Words with an apostrophe-less contraction that is not itself an English word in this
/// domain: "dont" is "do not", "thats" is "that is".
inline constexpr std::pair<std::string_view, std::string_view> kContractions[] = {
    {"dont", "do not"},     {"cant", "can not"},      {"wont", "will not"},     {"isnt", "is not"},
    {"arent", "are not"},   {"doesnt", "does not"},   {"didnt", "did not"},     {"shouldnt", "should not"},
    {"mustnt", "must not"}, {"wouldnt", "would not"}, {"couldnt", "could not"}, {"hasnt", "has not"},
    {"havent", "have not"}, {"wasnt", "was not"},     {"werent", "were not"},   {"aint", "is not"},
    {"cannot", "can not"},  {"im", "i am"},           {"ive", "i have"},        {"id", "i would"},
    {"youre", "you are"},   {"theyre", "they are"},   {"thats", "that is"},     {"whats", "what is"},
    {"hows", "how is"},     {"its", "it is"},         {"lets", "let us"},       {"theres", "there is"},
    {"wheres", "where is"}, {"whos", "who is"},       {"itll", "it will"},      {"youll", "you will"},
    {"shant", "shall not"}, {"b4", "before"},         {"thx", "thanks"},        {"pls", "please"},
    {"plz", "please"},       {"em", "them"},       {"tho", "though"},        {"rly", "really"},
    {"u", "you"},           {"r", "are"},         {"fr", "really"},         {"obv", "obviously"},     {"yday", "yesterday"},      {"obvs", "obviously"},    {"k", "ok"},              {"ta", "thanks"},
};

/// Hosts of "'s" that make it "is" (otherwise "'s" is a possessive and is dropped).
inline constexpr std::string_view kIsHosts[] = {"it", "that", "what", "there", "here", "where", "who", "how",
                                                 "he", "she", "this", "everything", "nothing", "which", "one",
                                                 "whatever", "order", "sequence", "plan"};

/// Verbs the rules name in their base form (their other forms are read by WordNet's
/// morphology, english.hpp: placing, placed, fitted, went).
inline constexpr std::string_view kVerbs[] = {
    "place",    "fit",     "mount",  "insert", "install", "add",     "attach",  "assemble", "slide",  "push",
    "press",    "seat",    "stack",  "load",   "torque",  "tighten", "screw",   "fasten",   "fix",    "join",
    "mate",     "position", "hold",  "keep",   "leave",   "save",    "move",    "carry",    "grab",   "grasp",
    "pick",     "drop",    "release", "handle", "use",    "need",    "want",    "like",     "finish", "start",
    "end",     "close",  "open",   "precede", "follow",  "wait",    "matter",   "prefer", "mind",
    "remember", "forget",  "cancel", "undo",   "scratch", "scrap",   "delete",  "remove",   "ignore", "disregard",
    "revoke",   "retract", "transport", "align", "orient", "release", "complete", "work",   "help",   "show",
    "tell",     "remind",  "count",  "decide", "depend",  "require", "lock",    "pass",     "rest",   "sit",
    "clip",     "snap",    "plug",   "settle", "touch",   "deal",    "order",   "sequence", "stay",   "happen",
    "fancy",    "suit",    "care",   "ask",    "mean",    "misspeak", "change", "correct",  "check",  "insist",
    "explain",  "walk",    "define", "specify", "let",     "enter",   "stand",    "try",    "thank",
    "begin",    "say",     "lay",    "come",    "go",      "get",     "put",      "set",    "build",
    "do",       "have",    "take",   "make",   "bring",   "misspeak",
};

/// British and American spellings: either form is read as the one the assembly uses.
inline constexpr std::pair<std::string_view, std::string_view> kSpellings[] = {
    {"colour", "color"},     {"grey", "gray"},       {"centre", "center"},   {"aluminium", "aluminum"},
    {"metre", "meter"},      {"fibre", "fiber"},     {"favourite", "favorite"}, {"organise", "organize"},
    {"prioritise", "prioritize"}, {"behaviour", "behavior"}, {"mould", "mold"}, {"tyre", "tire"},
};

/// Words that take a part's place as an instance adjective: "the top plate", "the left red
/// block", "the second faceplate". Each picks one part of the kind, and the same adjective
/// names the same part for the rest of the dialogue.
inline constexpr std::string_view kInstanceAdjectives[] = {
    "left", "right", "centre", "center", "middle", "top", "bottom", "upper", "lower", "base", "closing",
    "opening", "front", "back", "inner", "outer", "second", "third", "fourth", "1st", "2nd", "3rd", "4th",
    "righthand", "lefthand", "final", "initial",
};

/// Phrase rewrites, applied after contractions, verb forms and typo correction, longest
/// pattern first, left to right. The right side is what the grammar reads instead; an empty
/// right side drops the words and the answer reports them as ignored. Markers: "@soft" makes
/// the sentence soft advice; "anyorder" is a statement of freedom.
inline constexpr std::pair<std::string_view, std::string_view> kRewrites[] = {
    // preferences: the whole sentence is soft advice
    {"if possible", "@soft"}, {"if at all possible", "@soft"}, {"where possible", "@soft"},
    {"if that is possible", "@soft"}, {"if it is possible", "@soft"}, {"if poss", "@soft"}, {"where poss", "@soft"},
    {"if that is ok", "@soft"}, {"if that is okay", "@soft"}, {"if that is alright", "@soft"}, {"if it is okay", "@soft"},
    {"if that is ok with you", "@soft"}, {"if that is okay with you", "@soft"}, {"if that works", "@soft"},
    {"if that works for you", "@soft"}, {"if ok", "@soft"}, {"if okay", "@soft"}, {"but it is not a rule", "@soft"},
    {"it is not a rule", "@soft"}, {"not a rule", "@soft"}, {"but it is not a big deal", "@soft"},
    {"it is not a big deal", "@soft"}, {"not a big deal", "@soft"}, {"no big deal", "@soft"},
    {"is how i like it", "@soft"}, {"that is how i like it", "@soft"},
    {"not a preference", ""}, {"my preference", "@soft"}, {"preference only", "@soft"}, {"only a preference", "@soft"},
    {"a preference", "@soft"}, {"not compulsory", "@soft"}, {"not mandatory", "@soft"}, {"not required", "@soft"},
    {"when possible", "@soft"}, {"if you can", "@soft"}, {"if you could", "@soft"}, {"if feasible", "@soft"},
    {"where feasible", "@soft"}, {"ideally", "@soft"}, {"preferably", "@soft"}, {"optionally", "@soft"},
    {"it is preferred that", "@soft"}, {"it is preferred", "@soft"}, {"is preferred", "@soft"},
    {"it is my preference that", "@soft"},
    {"i would prefer", "@soft"}, {"i prefer", "@soft"}, {"prefer", "@soft"}, {"i would rather have", "@soft"},
    {"i would rather", "@soft"}, {"rather", "@soft"}, {"it would be nice if", "@soft"},
    {"it would be nicer if", "@soft"}, {"it would be lovely if", "@soft"}, {"it would be good if", "@soft"},
    {"it would be better if", "@soft"}, {"would be nice", "@soft"}, {"would be nicer", "@soft"},
    {"would be good", "@soft"}, {"would be lovely", "@soft"}, {"if it is easy", "@soft"},
    {"if it is not too much trouble", "@soft"}, {"if it is not too much bother", "@soft"},
    {"if not too much trouble", "@soft"}, {"but it is not a must", "@soft"}, {"it is not a must", "@soft"},
    {"not a must", "@soft"}, {"but it is not critical", "@soft"}, {"it is not critical", "@soft"},
    {"not critical", "@soft"}, {"not essential", "@soft"}, {"nice to have", "@soft"},
    {"soft constraint", "@soft"}, {"if is possible", "@soft"}, {"is possible", "@soft"}, {"i prefer so", "@soft"},
    {"i like", "@soft"}, {"i would like it if", "@soft"}, {"a wish", "@soft"}, {"my wish", "@soft"},
    // emphasis and request frames: no ordering meaning
    {"that is a must", ""}, {"that one is a must", ""}, {"this one is a must", ""}, {"is a must", ""}, {"a must", ""},
    // when the advice holds, not what it orders: "the lead before the adapter this time"
    {"this time", ""}, {"this week", ""}, {"this morning", ""}, {"this afternoon", ""}, {"this shift", ""},
    {"this batch", ""}, {"this round", ""}, {"every time", ""}, {"each time", ""}, {"for now", ""},
    {"no exceptions", ""}, {"that is not negotiable", ""}, {"not negotiable", ""}, {"of course", ""},
    {"for sure", ""}, {"at all", ""}, {"would you mind", ""}, {"would you be so kind as to", ""},
    {"would you be so kind", ""}, {"could you please", ""}, {"could you", ""}, {"can you please", ""},
    {"can you", ""}, {"will you", ""}, {"would you", ""}, {"please make sure", ""}, {"make sure that", ""},
    {"make sure", ""}, {"be sure to", ""}, {"ensure that", ""}, {"ensure", ""}, {"i need the robot to", ""},
    {"i need you to", ""}, {"i want the robot to", ""}, {"i want you to", ""}, {"i would like you to", ""},
    {"i would be grateful if you could", ""}, {"i would be grateful if", ""}, {"remember that", ""},
    {"remember to", ""}, {"keep in mind that", ""}, {"note that", ""}, {"do not forget that", ""},
    {"do not forget to", ""}, {"do not forget", ""}, {"it matters that", ""}, {"it is important that", ""},
    {"by the way", ""}, {"as well", ""}, {"thank you", ""}, {"if you do not mind", ""},
    {"i think that", ""}, {"i think", ""}, {"i believe that", ""}, {"i believe", ""}, {"i guess", ""},
    {"you know", ""}, {"let us", ""}, {"it is best to", ""}, {"try to", ""}, {"the robot", ""},
    {"i would like", ""}, {"i want", ""}, {"i need", ""}, {"you need", ""}, {"we need", ""},
    {"straight away", ""}, {"in place", ""}, {"into place", ""}, {"at once", ""}, {"in turn", ""},
    {"it is fine", ""}, {"that is fine", ""}, {"is fine", ""}, {"that is ok", ""}, {"it is ok", ""}, {"i would say", ""}, {"i mean it", ""},
    {"the order of", "~"}, {"the order between", "~"}, {"the order for", "~"}, {"the order in which", "~"},
    {"the sequence of", "~"}, {"the order", "~"}, {"their relative order", "~"}, {"their mutual order", "~"},
    {"relative order", "~"}, {"mutual order", "~"}, {"their order", "~"}, {"to me", "~"}, {"for me", "~"}, {"on the bench", "~"},
    {"on the table", "~"}, {"in the fixture", "~"}, {"on the fixture", "~"}, {"in the jig", "~"},
    {"go anywhere", "~"}, {"start on", "~"}, {"next to it", "~"}, {"next to them", "~"}, {"next to each other", "~"},
    {"next to", "~"}, {"for to close", "~"}, {"to close", "~"}, {"on top", "~"}, {"versus", "and"}, {"vs", "and"},
    {"relative to each other", "~"}, {"with respect to each other", "~"}, {"among themselves", "~"},
    {"relative to one another", "~"}, {"with respect to one another", "~"},
    // a topic in front: "with respect to the floor panel: it shall be fitted before either shelf"
    {"with respect to", ""}, {"with regard to", ""}, {"in respect of", ""}, {"as regards", ""},
    // an edge said as the job's step: "nailed on as the final operation", "is the final item"
    {"as the final operation", "last"}, {"the final operation", "last"}, {"as the final step", "last"},
    {"the final step", "last"}, {"the final item", "last"}, {"as the last operation", "last"},
    {"the last operation", "last"}, {"as the first operation", "first"}, {"the first operation", "first"},
    {"the first item", "first"},
    {"amongst themselves", "~"}, {"between themselves", "~"}, {"work back to the start", "~"}, {"work back", "~"},
    {"open it", "first"}, {"open the assembly", "first"},
    {"after all of that", "last"}, {"after all that", "last"}, {"after all of this", "last"},
    {"start the whole thing off", "first"}, {"start the whole thing", "first"}, {"start it all off", "first"},
    {"start everything off", "first"}, {"start it off", "first"}, {"either of the", "one"}, {"either of", "one"},
    {"either", "all"}, {"not matter when", "anyorder"}, {"do not matter when", "anyorder"}, {"do not care when", "anyorder"},
    {"start anything", "every other part"}, {"finish before", "before"}, {"finish after", "after"},
    {"complete before", "before"}, {"complete after", "after"}, {"matter when", "anyorder"}, {"not care when", "anyorder"},
    {"at the end", "last"}, {"at the start", "first"}, {"at the beginning", "first"},
    {"in that order", "in that order"}, {"in this order", "in that order"}, {"in the given order", "in that order"},
    {"in the same order", "in that order"}, {"in the order given", "in that order"}, {"in order", "in that order"},
    // prohibitions: "it is forbidden to put the disc on before the hub" is "never ..."
    {"it is forbidden to", "never"}, {"forbidden to", "never"}, {"it is not allowed to", "never"},
    {"not allowed to", "never"}, {"it is not permitted to", "never"}, {"not permitted to", "never"},
    {"not allowed", "never"}, {"not permitted", "never"}, {"nothing else is allowed to", "not every other part"},
    {"nothing is allowed to", "not every other part"}, {"nothing else is permitted to", "not every other part"},
    {"it is prohibited to", "never"}, {"is forbidden", "never"}, {"1st", "first"},
    // relations
    {"in front of", "before"}, {"prior to", "before"}, {"ahead of", "before"}, {"earlier than", "before"},
    {"sooner than", "before"}, {"later than", "after"}, {"before than", "before"}, {"before of", "before"}, {"after of", "after"},
    {"after than", "after"}, {"on top of", "after"}, {"subsequent to", "after"}, {"subsequently to", "after"},
    {"upon completion of", "after"}, {"on completion of", "after"}, {"after completion of", "after"},
    // emphasis of a negation: "under no circumstances does the hub go on ahead of the bearing",
    // "shall not, under any circumstances, be nailed before ..."
    {"under no circumstances", "never"}, {"in no circumstances", "never"}, {"on no account", "never"},
    {"under any circumstances", ""}, {"in any circumstances", ""}, {"on any account", ""},
    // "after the last bolt" is after every bolt, "before the first bolt" before every one
    {"after the last", "after every"}, {"after the final", "after every"}, {"before the first", "before every"},
    {"until the last", "until every"},
    // "every single one of them" is every one; "not a single nut" is no nut
    {"every single", "every"}, {"each single", "each"}, {"not a single", "not a"}, {"never a single", "never a"},
    {"not one single", "not a"}, {"none of the", "never the"}, {"none of these", "never the"}, {"none of those", "never the"},
    {"none of", "never"},
    // adjacency, which Heed does not represent: refused with that reason (docs/grammar.md)
    {"right before", "@adjacent"}, {"just before", "@adjacent"}, {"directly before", "@adjacent"},
    {"immediately before", "@adjacent"}, {"straight after", "@adjacent"}, {"right after", "@adjacent"},
    {"just after", "@adjacent"}, {"directly after", "@adjacent"}, {"immediately after", "@adjacent"},
    {"straight before", "@adjacent"}, {"immediately followed by", "@adjacent"}, {"directly followed by", "@adjacent"},
    {"back to back", "@adjacent"},
    {"one after the other", "@adjacent"}, {"in a row", "@adjacent"}, {"with nothing in between", "@adjacent"},
    {"nothing in between", "@adjacent"}, {"no gap", "@adjacent"}, {"depend on", "after"}, {"underneath", "before"}, {"beneath", "before"},
    {"below", "before"}, {"under", "before"}, {"above", "after"}, {"follow by", "then"},
    {"after which", "then"}, {"then after that", "then"}, {"and after that", "then"}, {"after this", "after that"},
    {"before this", "before that"}, {"till", "until"}, {"til", "until"}, {"untill", "until"},
    {"not until", "until"}, {"as soon as", "after"}, {"only when", "after"}, {"only once", "after"},
    {"only after", "after"}, {"once", "after"}, {"when", "after"}, {"ahead", "before"},
    // the start and the end
    {"to start with", "first"}, {"to begin with", "first"}, {"to start", "first"}, {"to begin", "first"},
    {"the first thing is", "first"}, {"first thing is", "first"}, {"first thing", "first"},
    {"the last thing is", "last"}, {"last thing is", "last"}, {"last part is", "last"}, {"last step is", "last"},
    {"to finish", "last"}, {"to finish off", "last"}, {"to finish up", "last"}, {"to end", "last"},
    {"at the finish", "last"}, {"at end", "last"}, {"at the close", "last"}, {"the closing part", "the last part"},
    {"the closing piece", "the last part"}, {"the final part", "the last part"}, {"the final piece", "the last part"},
    {"the opening part", "the first part"}, {"the starting part", "the first part"},
    {"nothing precede", "first"}, {"nothing may precede", "first"}, {"nothing can precede", "first"},
    {"nothing must precede", "first"}, {"nothing should precede", "first"}, {"nothing before", "first"},
    {"nothing go before", "first"}, {"nothing come before", "first"}, {"nothing may go before", "first"},
    {"nothing can go before", "first"}, {"nothing may come before", "first"}, {"nothing can come before", "first"},
    {"any other", "every other"}, {"nothing follow", "last"}, {"go ahead and", ""}, {"go ahead", ""}, {"nothing may follow", "last"}, {"nothing can follow", "last"}, {"nothing after", "last"},
    {"nothing go after", "last"}, {"nothing come after", "last"}, {"nothing may go after", "last"},
    {"nothing can go after", "last"}, {"nothing may come after", "last"}, {"nothing can come after", "last"},
    {"to end with", "last"}, {"to wrap up", "last"}, {"to close up", "last"},
    {"for starters", "first"}, {"in the beginning", "first"}, {"for the beginning", "first"},
    {"at the very beginning", "first"}, {"at the very start", "first"}, {"right at the start", "first"},
    {"at the begin", "first"}, {"as the first part", "first"}, {"as the first one", "first"}, {"as first", "first"},
    {"in the end", "last"}, {"in the last", "last"}, {"for the end", "last"}, {"for last", "last"},
    {"until the end", "last"}, {"to the end", "last"}, {"as the last part", "last"}, {"as the last one", "last"},
    {"as last", "last"}, {"at the very top", "last"}, {"at the top", "last"}, {"finish it off", "last"},
    {"finish off with", "finish with"}, {"kick off with", "start with"}, {"kick off by", "start with"},
    {"kick it off with", "start with"}, {"finish off", "last"}, {"close it up with", "end with"}, {"close with", "end with"},
    {"close everything", "last"}, {"close it up", "last"}, {"close it", "last"}, {"close the stack", "last"},
    {"close the assembly", "last"}, {"open with", "start with"}, {"start from", "start with"},
    {"the very last", "the last"}, {"the very first", "the first"}, {"at the very end", "at the end"},
    {"first of all ,", ""}, {"hold off on", "~"}, {"hold back on", "~"}, {"wait with", "~"}, {"in a cross pattern", ""}, {"cross pattern", ""}, {"in a star pattern", ""},
    {"star pattern", ""}, {"crosswise", ""},
    {"the job is finish once", "finish with"}, {"the job is finish when", "finish with"}, {"the job is finished once", "finish with"},
    {"the job is finished when", "finish with"}, {"the job is do once", "finish with"}, {"the job is do when", "finish with"},
    {"the job is complete once", "finish with"}, {"the job is complete when", "finish with"}, {"the assembly is finish once", "finish with"},
    {"the assembly is finish when", "finish with"}, {"the assembly is finished once", "finish with"}, {"the assembly is finished when", "finish with"},
    {"the assembly is do once", "finish with"}, {"the assembly is do when", "finish with"}, {"the assembly is complete once", "finish with"},
    {"the assembly is complete when", "finish with"}, {"it is finish once", "finish with"}, {"it is finish when", "finish with"},
    {"it is finished once", "finish with"}, {"it is finished when", "finish with"}, {"it is do once", "finish with"},
    {"it is do when", "finish with"}, {"it is complete once", "finish with"}, {"it is complete when", "finish with"},
    {"is the datum part ,", ","}, {"is the datum ,", ","}, {"is the datum part", "first"}, {"is the datum", "first"},
    {"the datum part", "the first part"}, {"is the terminal operation", "last"}, {"the terminal operation", "last"},
    {"is the terminal step", "last"}, {"the terminal step", "last"},
    {"is the last thing before", "after every other part except"}, {"the last thing before", "after every other part except"},
    {"be the last piece before", "after every other part except"}, {"be the last pieces before", "after every other part except"},
    {"be the last part before", "after every other part except"}, {"be the last parts before", "after every other part except"},
    {"be the last thing before", "after every other part except"}, {"be the last one before", "after every other part except"},
    {"is the last one before", "after every other part except"}, {"is the last part before", "after every other part except"},
    // groups
    {"everything else", "every other part"}, {"anything else", "every other part"},
    {"all the others", "all other parts"}, {"all the rest", "all other parts"}, {"all others", "all other parts"},
    {"the others", "the other ones"},
    {"the rest of them", "all other parts"}, {"the rest of the", "the remaining"}, {"the rest", "all other parts"},
    {"whatever is left", "every other part"}, {"whatever remains", "every other part"},
    {"all that is left", "every other part"}, {"what is left", "every other part"},
    {"everything but", "every other part except"}, {"anything but", "every other part except"},
    {"all but", "every other part except"}, {"everything", "every other part"}, {"anything", "every other part"},
    {"nothing else", "not every other part"}, {"nothing", "not every other part"}, {"all parts", "every other part"}, {"all the parts", "every other part"},
    {"every part", "every other part"}, {"all the pieces", "every other part"},
    {"start every other part", "every other part"}, {"except for", "except"}, {"apart from", "except"},
    {"other than", "except"}, {"besides", "except"}, {"excluding", "except"}, {"but not", "except"},
    {"in between", "between"}, {"in the middle ,", ""}, {"in the middle", ""},
    {"one of the", "one"}, {"one of", "one"},
    {"any of the", "all the"}, {"both of them", "them"}, {"all of it", "them"}, {"both of those", "them"}, {"all of them", "them"},
    {"the two of them", "them"}, {"they", "them"}, {"between them", "them"},
    // follow-ups that repeat the previous line with other parts
    {"the same go for", "same"}, {"the same for", "same"}, {"same go for", "same"}, {"same for", "same"},
    {"the same with", "same"}, {"same with", "same"}, {"likewise", "same"}, {"same thing for", "same"},
    {"the same apply to", "same"}, {"same apply to", "same"},
    // statements of freedom
    {"in any order", "anyorder"}, {"any order", "anyorder"}, {"in any sequence", "anyorder"},
    {"any sequence", "anyorder"}, {"in whatever order", "anyorder"}, {"whatever order", "anyorder"},
    {"in whichever order", "anyorder"}, {"whichever order", "anyorder"}, {"in either order", "anyorder"},
    {"which one goes first", "~"}, {"which goes first", "~"}, {"which one goes in first", "~"},
    {"they are all the same", "~"}, {"they are the same", "~"}, {"they look the same", "~"},
    {"either order", "anyorder"}, {"either way round", "anyorder"}, {"either way", "anyorder"},
    {"in no particular order", "anyorder"}, {"no particular order", "anyorder"}, {"whenever you want", "anyorder"},
    {"whenever you like", "anyorder"}, {"whenever", "anyorder"}, {"at any point", "anyorder"},
    {"at any time", "anyorder"}, {"any time", "anyorder"}, {"anytime", "anyorder"}, {"wherever", "anyorder"},
    {"anywhere", "anyorder"}, {"it do not matter", "anyorder"}, {"do not matter", "anyorder"},
    {"do not really matter", "anyorder"}, {"not matter", "anyorder"}, {"no matter", "anyorder"},
    {"it make no difference", "anyorder"}, {"make no difference", "anyorder"}, {"no difference", "anyorder"},
    {"it is up to you", "anyorder"}, {"up to you", "anyorder"}, {"your choice", "anyorder"},
    {"your call", "anyorder"}, {"free", "anyorder"}, {"freely", "anyorder"}, {"unconstrained", "anyorder"},
    {"is not important", "anyorder"}, {"not important", "anyorder"}, {"irrelevant", "anyorder"},
    {"do not care", "anyorder"}, {"not care", "anyorder"}, {"as you please", "anyorder"},
    {"as you like", "anyorder"}, {"however you like", "anyorder"}, {"whichever suit you", "anyorder"},
    {"whatever suit you", "anyorder"}, {"whatever you fancy", "anyorder"}, {"you fancy", "anyorder"},
    {"i do not mind", "anyorder"}, {"do not mind", "anyorder"}, {"either one first", "anyorder"},
    {"either one", "anyorder"}, {"both ways", "anyorder"}, {"whichever", "anyorder"},
    // indifference said of the worker or of the order: "I have no preference", "it is equal to
    // me", "I'm not fussed", "either is fine", "take them how you want", "it plays no role"
    {"no preference", "anyorder"}, {"not fussed", "anyorder"}, {"not fussy", "anyorder"},
    {"not bothered", "anyorder"}, {"not bother", "anyorder"}, {"is equal to me", "anyorder"},
    {"equal to me", "anyorder"}, {"that is equal", "anyorder"}, {"is egal", "anyorder"}, {"egal", "anyorder"},
    {"play no role", "anyorder"}, {"no role", "anyorder"}, {"all one to me", "anyorder"},
    {"all the same to me", "anyorder"}, {"idc", "anyorder"}, {"either is fine", "anyorder"},
    {"either is ok", "anyorder"}, {"either works", "anyorder"}, {"either one is fine", "anyorder"},
    {"you decide", "anyorder"}, {"you choose", "anyorder"}, {"your decision", "anyorder"},
    {"how you want", "anyorder"}, {"how you like", "anyorder"}, {"whichever way", "anyorder"},
    {"any way you like", "anyorder"}, {"as you want", "anyorder"}, {"when you want", "anyorder"},
    {"whatever you want", "anyorder"}, {"whatever you like", "anyorder"}, {"whatever is easier", "anyorder"},
    {"whatever is easiest", "anyorder"}, {"any moment", "anyorder"}, {"at any moment", "anyorder"},
    {"is immaterial", "anyorder"}, {"immaterial", "anyorder"}, {"is not specified", "anyorder"},
    {"is of no consequence", "anyorder"}, {"of no consequence", "anyorder"}, {"there is no requirement", "anyorder"},
    {"no requirement", "anyorder"},
    {"no particular view", "anyorder"}, {"no view", "anyorder"}, {"in the slightest", ""},
    {"not matter very much", "anyorder"}, {"not matter much", "anyorder"},
};

/// Words dropped without comment: verbs of placing, auxiliaries and modals, particles and
/// subject pronouns. The construction around them carries the meaning.
inline constexpr std::string_view kQuietWords[] = {
    "be", "is", "are", "am", "was", "were", "been", "being", "will", "would", "shall", "should", "must",
    "may", "might", "can", "could", "ought", "to", "have", "do", "go", "come", "get", "put", "place",
    "fit", "mount", "insert", "install", "add", "attach", "assemble", "slide", "push", "press", "set", "lay",
    "seat", "sit", "stack", "build", "load", "torque", "tighten", "screw", "fasten", "fix", "join", "mate",
    "position", "hold", "keep", "leave", "save", "take", "bring", "move", "carry", "grab", "grasp", "pick",
    "release", "handle", "use", "need", "want", "in", "on", "into", "onto", "down", "up", "off", "back", "out",
    "through", "inside", "over", "there", "here", "ready", "you", "i", "we", "let", "wait", "for", "with",
    "order", "sequence", "step", "stage", "always", "only", "just", "really", "still", "already", "again",
    "also", "too", "lock", "pass", "clip", "snap", "settle", "enter", "stand", "happen",
    "deal", "complete", "so", "very", "whole", "entire", "entirely", "stay",
    "transport", "align", "orient", "drop", "touch", "try", "make", "fine", "good", "ok", "okay", "well",
    "now", "right", "alright", "please", "kindly", "thanks", "thank", "cheers", "though", "anyway", "obviously",
    "naturally", "definitely", "honestly", "basically", "simply", "course", "sure", "which", "where", "hmm", "um", "uh", "mate", "guys", "buddy", "robot", "cobot", "arm",
    "machine", "as", "like", "if", "of", "by", "job", "my", "your", "our", "its",
    "their", "his", "her", "own", "say", "suit", "whether", "instead", "me", "us", "bench", "table", "fixture", "jig", "hole", "bore", "side", "hand", "operation", "done", "finished", "installed", "seated",
};

/// Dropped words that the answer lists as ignored: politeness, fillers, discourse markers.
inline constexpr std::string_view kReportedWords[] = {
    "please", "kindly", "thanks", "thank", "cheers", "though", "anyway", "obviously", "naturally", "definitely",
    "honestly", "basically", "simply", "hmm", "um", "uh", "mate", "guys", "buddy", "robot", "cobot",
    "also", "too", "really", "ok", "okay", "well", "now", "right", "alright", "so", "fine", "good", "if",
    "always", "just", "only", "still", "already", "again", "course", "sure", "lovely", "great", "perfect",
    "cool", "understood", "hello", "hi", "hey", "morning", "afternoon", "evening", "actually", "correction",
    "sorry", "oops", "apologies", "wrong", "meant", "mean", "instead", "yes", "yeah", "yep", "nope", "wow",
    "reverse", "swap", "flip", "pattern", "among", "within", "ie", "namely", "lol", "lmao", "haha", "hahaha",
    "hehe", "ngl", "tbh", "idk", "imo", "btw", "omg", "bro", "dude", "innit", "yall", "nah", "yeah",
};

/// Words of questions and corrections: known, so that they are never read as typos of others.
inline constexpr std::string_view kQuestionWords[] = {
    "how", "why", "what", "which", "who", "where", "when", "many", "much", "free", "open", "undecided",
    "unordered", "decide", "decided", "unconstrained", "undetermined", "strict", "enough", "cycle", "pin",
    "over", "under", "constrain", "constrained", "correct", "right", "happen", "plan", "left", "possible",
    "possibilities", "ways", "way", "options", "count", "cardinality", "sequences", "orders", "tell", "remind",
    "show", "explain", "wonder", "ask", "about", "bit", "line", "wish", "advice", "constraint", "rule", "number",
    "item", "requirement", "last", "cancel", "undo", "scratch", "scrap", "forget", "delete", "remove", "disregard",
    "revoke", "retract", "strike", "erase", "misspoke", "misspeak", "back", "mind", "changed", "change",
    "remaining", "count", "solution", "set", "status", "doing", "going", "progress", "too",
};

}  // namespace heed::grammar::phrases
