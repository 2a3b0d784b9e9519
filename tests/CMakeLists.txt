find_package(GTest REQUIRED)

# Shared helpers for every test: paths to the source tree, golden-file comparison.
add_library(heed_test_support STATIC support/test_support.cpp)
target_include_directories(heed_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Private: only test_support.cpp sees the absolute paths, so the other test sources compile
# the same in any checkout (and ccache can reuse them across clones).
target_compile_definitions(heed_test_support PRIVATE
  HEED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEED_BUILD_DIR="${PROJECT_BINARY_DIR}"
  HEED_CMAKE="${CMAKE_COMMAND}"
  HEED_CPACK="${CMAKE_CPACK_COMMAND}"
  HEED_BINARY="$<TARGET_FILE:heed>")
target_link_libraries(heed_test_support PUBLIC heed_core GTest::gtest GTest::gmock nlohmann_json::nlohmann_json PRIVATE heed_warnings)

# heed_add_test(NAME [INTERNALS] [LIBS lib...]): tests/NAME.cpp, one file per unit, joins one
# of two GoogleTest executables: heed_tests (black-box: only what the libraries export) or,
# with INTERNALS, heed_tests_internals (white-box tests of a library's private units, which
# they include as "learn/rng.hpp", "store/codec.hpp", "repl/session.hpp", "grammar/front.hpp").
# Two executables instead of one per file, each built as a few unity batches: every test file
# compiled GoogleTest and nlohmann/json again and linked its own executable, 53 links per
# flavour, which was more than half of a cold ASan build (640 of 1,147 CPU seconds;
# docs/design.md "CI time").
# ctest still runs every test in a process of its own (gtest_discover_tests).
function(heed_add_test name)
  cmake_parse_arguments(ARG "INTERNALS" "" "LIBS" ${ARGN})
  set(kind heed_tests)
  if(ARG_INTERNALS)
    set(kind heed_tests_internals)
  endif()
  set_property(GLOBAL APPEND PROPERTY ${kind}_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  set_property(GLOBAL APPEND PROPERTY ${kind}_LIBS ${ARG_LIBS})
endfunction()
include(GoogleTest)
# heed_finish_tests(): builds the two executables from the files heed_add_test gathered.
function(heed_finish_tests)
  foreach(kind heed_tests heed_tests_internals)
    get_property(sources GLOBAL PROPERTY ${kind}_SOURCES)
    get_property(libs GLOBAL PROPERTY ${kind}_LIBS)
    list(REMOVE_DUPLICATES libs)
    add_executable(${kind} ${sources})
    target_link_libraries(${kind} PRIVATE heed_test_support GTest::gtest_main heed_warnings ${libs})
    if(kind STREQUAL heed_tests_internals)
      target_include_directories(${kind} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
    endif()
    # Batches of six files: the anonymous namespaces of a batch share one translation unit,
    # so test files name their helpers apart (the build says so when two collide).
    set_target_properties(${kind} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
    add_dependencies(${kind} heed heed_dist)  # heed_dist: the man pages and completion the install tests read
    # The attack suite runs as one ctest of its own, Serve.Hostile, and so does the .deb,
    # Package.Deb (below).
    gtest_discover_tests(${kind} DISCOVERY_TIMEOUT 120 TEST_FILTER -Hostile.*:Package.*)
  endforeach()
endfunction()

# One file per unit, named after it, grouped by the library the unit belongs to.

# The harness itself: waiting for processes and terminals.
heed_add_test(test_support)

# heed_core
heed_add_test(test_partset)
heed_add_test(test_assembly)
heed_add_test(test_constraints)
heed_add_test(test_costs)
heed_add_test(test_counting)
heed_add_test(test_asking)
heed_add_test(test_potential)
heed_add_test(test_generate)
heed_add_test(test_graph)
heed_add_test(test_gnuplot)
heed_add_test(test_edit_distance)
heed_add_test(test_input_file)
heed_add_test(test_vocabulary INTERNALS)

# heed_grammar
heed_add_test(test_english INTERNALS LIBS heed_grammar)
heed_add_test(test_normalise INTERNALS LIBS heed_grammar)
heed_add_test(test_front INTERNALS LIBS heed_grammar)
heed_add_test(test_freedom INTERNALS LIBS heed_grammar)
heed_add_test(test_remarks INTERNALS LIBS heed_grammar)
heed_add_test(test_resolver LIBS heed_grammar)
heed_add_test(test_paraphrase LIBS heed_grammar)
heed_add_test(test_translator LIBS heed_grammar)
# Language understanding measured on the corpora with the shared judge (docs/grammar.md):
# the development set must stay at its level, and the measuring-only set is reported.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Language.DevelopmentCorpus
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/corpus/score.py $<TARGET_FILE:heed>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/dev --need 0.90 --max-wrong 0.01)
add_test(NAME Language.MeasuringOnlyCorpus
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/corpus/score.py $<TARGET_FILE:heed>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/measure --max-wrong 0.03)
# The broad corpus (tests/corpus/README.md): eight assemblies, 41 writers split by writer. Its
# figures are far from the issue's goal (docs/grammar.md); these floors only stop them falling.
add_test(NAME Language.BroadDevelopmentCorpus
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/corpus/score.py $<TARGET_FILE:heed>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/broad/dev --need 0.64 --max-wrong 0.017)
add_test(NAME Language.BroadMeasuringOnlyCorpus
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/corpus/score.py $<TARGET_FILE:heed>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/broad/measure --need 0.62 --max-wrong 0.022)

# heed_learn
heed_add_test(test_rng INTERNALS LIBS heed_learn)
heed_add_test(test_policy INTERNALS LIBS heed_learn)
heed_add_test(test_tables INTERNALS LIBS heed_learn)
heed_add_test(test_hyperparameters LIBS heed_learn)
heed_add_test(test_environment LIBS heed_learn)
heed_add_test(test_learner INTERNALS LIBS heed_learn)
heed_add_test(test_convergence INTERNALS LIBS heed_learn)  # the learner over 20,000 episodes (not timed)
heed_add_test(test_experiment LIBS heed_learn)

# heed_store (docs/persistence.md)
heed_add_test(test_codec INTERNALS LIBS heed_store)
heed_add_test(test_database LIBS heed_store SQLite::SQLite3)

# heed_repl
heed_add_test(test_commands INTERNALS LIBS heed_repl)
heed_add_test(test_ask INTERNALS LIBS heed_repl)
heed_add_test(test_session INTERNALS LIBS heed_repl SQLite::SQLite3)
heed_add_test(test_trainer INTERNALS LIBS heed_repl)
heed_add_test(test_count_worker INTERNALS LIBS heed_repl)
heed_add_test(test_cost_report INTERNALS LIBS heed_repl)
heed_add_test(test_questions LIBS heed_repl)
heed_add_test(test_examples INTERNALS LIBS heed_repl)
heed_add_test(test_replay LIBS heed_repl)
heed_add_test(test_defaults INTERNALS LIBS heed_repl)
heed_add_test(test_live_session LIBS heed_repl)
heed_add_test(test_demonstrations LIBS heed_repl)
# The REPL as a user meets it, through the heed binary: pipes, a pseudo-terminal (the line
# editor), a session file, and the durability kill test.
heed_add_test(test_repl)
heed_add_test(test_repl_ask)
heed_add_test(test_cli_demo)
heed_add_test(test_line_editor)
heed_add_test(test_repl_db LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
heed_add_test(test_durability LIBS nlohmann_json::nlohmann_json)

# heed_cli: one file per subcommand beside the options shared by all (test_cli).
heed_add_test(test_cli LIBS heed_cli)
heed_add_test(test_cli_translate)
heed_add_test(test_cli_plan LIBS nlohmann_json::nlohmann_json)
heed_add_test(test_cli_bench LIBS nlohmann_json::nlohmann_json)

# heed_serve (docs/web.md): the request rules and dot as units; then the server itself, the
# build's own heed binary, over real HTTP on loopback (its rules, a soak of concurrent
# clients) and its page in a real browser (Debian's chromium, driven by python3-selenium).
heed_add_test(test_guard INTERNALS LIBS heed_serve)
heed_add_test(test_dot_svg INTERNALS LIBS heed_serve)
# Serve.Hostile: the attacks of issue 25 replayed against the build's own heed serve on
# loopback (docs/web.md, "Limits"): the gtest suite Hostile, one process, about 20 s.
heed_add_test(test_serve_hostile)
add_test(NAME Serve.Security
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serve/test_serve_security.py $<TARGET_FILE:heed>)
add_test(NAME Serve.Session
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serve/test_serve_session.py $<TARGET_FILE:heed>)
# 3 000 requests in the release build (about 5 s on two free cores), 1 200 under a sanitizer
# (about 30 s under TSan on a loaded machine); sanitizers keep freed memory in quarantine, so
# resident memory is checked in the release build only.
if(HEED_SANITIZE)
  set(HEED_SOAK_ARGS --iterations 50)
else()
  set(HEED_SOAK_ARGS --iterations 125 --check-memory)
endif()
add_test(NAME Serve.Soak
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serve/test_serve_soak.py $<TARGET_FILE:heed> ${HEED_SOAK_ARGS})
# Debian's python3-selenium is installed for Debian's own python3, which need not be the first
# python3 on the PATH.
find_program(HEED_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HEED_DEBIAN_PYTHON)
  set(HEED_DEBIAN_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME Serve.Browser
  COMMAND ${HEED_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/serve/test_serve_browser.py $<TARGET_FILE:heed>
          --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(Serve.Security Serve.Session Serve.Soak Serve.Browser PROPERTIES TIMEOUT 600)

# Installing (docs/design.md, "Install"): cmake --install into a temporary DESTDIR, the
# installed heed run from elsewhere, its version, man pages and bash completion.
heed_add_test(test_install)
# Package.Deb: scripts/package's CPack run on this tree into a temporary directory, the .deb
# read back with dpkg-deb (6 s alone, 21 s beside the suite at -j2). The package is made from the release build, so the
# sanitizer trees do not build one (an ASan heed is never shipped).
heed_add_test(test_package)
# scripts/install-deps (docs/design.md, "Install sets"): the run set is part of the test set and
# names only packages the heed target's build reads or runs, or whose programs heed starts; it
# reads this Ninja build tree (ninja -t commands, -t deps), so it is there with Ninja only, and
# in the release tree only: scripts/run builds that one (gcc); the sanitizer trees are clang's
# or instrumented, and say nothing about what scripts/run needs.
if(CMAKE_GENERATOR STREQUAL "Ninja" AND NOT HEED_SANITIZE)
  add_test(NAME Install.RunSetIsWhatHeedUses
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_deps.py
            ${PROJECT_SOURCE_DIR}/scripts/install-deps ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

heed_finish_tests()
add_test(NAME Serve.Hostile COMMAND heed_tests --gtest_filter=Hostile.*)
set_tests_properties(Serve.Hostile PROPERTIES TIMEOUT 600)
if(NOT HEED_SANITIZE)
  add_test(NAME Package.Deb COMMAND heed_tests --gtest_filter=Package.*)
  set_tests_properties(Package.Deb PROPERTIES TIMEOUT 300 LABELS package)
endif()

if(HEED_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The layering the build enforces (docs/design.md): with the include paths heed_core and
# heed_learn export, a public header compiles, and a private header of heed_learn, or the
# header of heed_store (a library above them), is not found.
# heed_add_layering_test(NAME SOURCE [MISSING header]): compiles tests/layering/SOURCE with
# those include paths; with MISSING, passes only when the compiler cannot find `header`.
function(heed_add_layering_test name source)
  cmake_parse_arguments(ARG "" "MISSING" "" ${ARGN})
  add_test(NAME Layering.${name}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
            "-I$<JOIN:$<TARGET_PROPERTY:heed_core,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
            "-I$<JOIN:$<TARGET_PROPERTY:heed_learn,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
            ${CMAKE_CURRENT_SOURCE_DIR}/layering/${source}
    COMMAND_EXPAND_LISTS)
  if(ARG_MISSING)
    # gcc: "learn/tables.hpp: No such file or directory"; clang: "'learn/tables.hpp' file not found"
    set_tests_properties(Layering.${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${ARG_MISSING}: No such file or directory;'${ARG_MISSING}' file not found")
  endif()
endfunction()
heed_add_layering_test(APublicHeaderCompiles public_learn.cpp)
heed_add_layering_test(APrivateHeaderIsNotExported private_learn.cpp MISSING learn/tables.hpp)
heed_add_layering_test(APrivateHeaderByItsNameIsNotExported private_learn_bare.cpp MISSING tables.hpp)
heed_add_layering_test(AnUnlinkedLibrarysHeaderIsNotFound unlinked_store.cpp MISSING heed/store.hpp)
