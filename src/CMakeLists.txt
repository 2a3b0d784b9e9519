# Every library exports only its include/ folder (its public headers) and keeps its own
# folder private: a library that includes another's private header, or the header of a
# library it does not link, does not compile (docs/design.md, "Modules").

# heed_core: the assembly model and the constraint library (no Spirit, no I/O on hot paths).
file(GLOB HEED_BUILTIN_ASSEMBLIES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assemblies/*.toml)
set(HEED_BUILTIN_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_assemblies.cpp)
add_custom_command(
  OUTPUT ${HEED_BUILTIN_CPP}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${HEED_BUILTIN_ASSEMBLIES}" -DOUTPUT=${HEED_BUILTIN_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${HEED_BUILTIN_ASSEMBLIES} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the built-in assemblies"
  VERBATIM)

# The version (from project() in CMakeLists.txt, its one place) and the commit it is built
# from (read at every build, cmake/commit.cmake): `heed --version`, `heed info --json`, the page.
set(HEED_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(core/version.hpp.in ${HEED_GENERATED_INCLUDE}/heed/version.hpp @ONLY)
set(HEED_COMMIT_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_custom_target(heed_commit
  BYPRODUCTS ${HEED_COMMIT_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUTPUT=${HEED_COMMIT_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
  COMMENT "Reading the commit heed is built from"
  VERBATIM)

add_library(heed_core
  core/asking.cpp
  core/assembly.cpp
  core/closure.cpp
  core/constraints.cpp
  core/costs.cpp
  core/counting.cpp
  core/edit_distance.cpp
  core/potential.cpp
  core/generate.cpp
  core/graph.cpp
  core/input_file.cpp
  core/toml_limits.cpp
  core/vocabulary.cpp
  core/version.cpp
  core/data_dir.cpp
  ${HEED_BUILTIN_CPP}
  ${HEED_COMMIT_CPP})
target_include_directories(heed_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include ${HEED_GENERATED_INCLUDE}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
add_dependencies(heed_core heed_commit)
# Where an installed heed finds share/heed (the shipped assemblies and transcripts): relative
# to its own binary, so that any --prefix and a DESTDIR tree work alike (docs/design.md, "Install").
file(RELATIVE_PATH HEED_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/heed)
set_source_files_properties(core/data_dir.cpp PROPERTIES COMPILE_DEFINITIONS "HEED_DATA_FROM_BIN=\"${HEED_DATA_FROM_BIN}\"")
target_link_libraries(heed_core PUBLIC fmt::fmt PRIVATE heed_warnings tomlplusplus::tomlplusplus)
# data_dir.cpp (its own definition) and the generated units stay alone.
heed_unity_group(heed_core model core/assembly.cpp core/input_file.cpp core/toml_limits.cpp core/vocabulary.cpp
  core/version.cpp core/edit_distance.cpp core/graph.cpp core/asking.cpp core/closure.cpp)
heed_unity_group(heed_core constraints core/constraints.cpp core/costs.cpp core/counting.cpp core/potential.cpp
  core/generate.cpp)

# heed_learn: the simulated environment, MAXQ-0 with dynamic PBRS, the baselines, experiments.
add_library(heed_learn
  learn/environment.cpp
  learn/hyperparameters.cpp
  learn/agent.cpp
  learn/learner.cpp
  learn/experiment.cpp
  learn/schedule.cpp)
target_include_directories(heed_learn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/learn/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/learn)
target_link_libraries(heed_learn PUBLIC heed_core Threads::Threads PRIVATE heed_warnings)
heed_unity_group(heed_learn all learn/environment.cpp learn/hyperparameters.cpp learn/agent.cpp learn/learner.cpp
  learn/experiment.cpp learn/schedule.cpp)

# heed_store: sessions in an embedded SQLite database (WAL): advice, fitness-table checkpoints.
add_library(heed_store
  store/sqlite.cpp
  store/codec.cpp
  store/database.cpp)
target_include_directories(heed_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/store/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/store)
target_link_libraries(heed_store PUBLIC heed_core heed_learn PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json heed_warnings)
heed_unity_group(heed_store all store/sqlite.cpp store/codec.cpp store/database.cpp)

# heed_repl: the advice REPL (readline), the background trainer thread, transcript replay.
add_library(heed_repl
  repl/session.cpp
  repl/session_ask.cpp
  repl/ask.cpp
  repl/demonstrations.cpp
  repl/count_worker.cpp
  repl/latency.cpp
  repl/live_session.cpp
  repl/commands.cpp
  repl/outcome_json.cpp
  repl/cost_report.cpp
  repl/examples.cpp
  repl/line_editor.cpp
  repl/questions.cpp
  repl/repl.cpp
  repl/replay.cpp)
target_include_directories(heed_repl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/repl/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/repl)
target_link_libraries(heed_repl PUBLIC heed_core heed_learn heed_grammar nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE heed_warnings PkgConfig::READLINE)
# The units that include session.hpp, and the others.
heed_unity_group(heed_repl session repl/session.cpp repl/session_ask.cpp repl/commands.cpp repl/cost_report.cpp
  repl/latency.cpp repl/live_session.cpp repl/repl.cpp)
heed_unity_group(heed_repl parts repl/ask.cpp repl/count_worker.cpp repl/examples.cpp repl/line_editor.cpp
  repl/outcome_json.cpp repl/questions.cpp repl/replay.cpp)

# heed_cli: the subcommands; main.cpp only hands argv over.
add_library(heed_cli
  cli/cli.cpp
  cli/common.cpp
  cli/info.cpp
  cli/generate.cpp
  cli/replay.cpp
  cli/experiment.cpp
  cli/translate.cpp
  cli/demo.cpp)
target_include_directories(heed_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(heed_cli PUBLIC heed_core heed_grammar heed_learn heed_repl CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE heed_warnings)

add_executable(heed main.cpp)
target_link_libraries(heed PRIVATE heed_cli heed_warnings)

# Sessions in SQLite (docs/persistence.md): the Greedy Action Selector and the export read a database.
target_sources(heed_cli PRIVATE cli/stored_session.cpp cli/plan.cpp cli/export.cpp)
target_link_libraries(heed_cli PUBLIC heed_store)
target_link_libraries(heed_repl PUBLIC heed_store)

# heed bench: speed and memory figures (docs/performance.md).
target_sources(heed_cli PRIVATE cli/bench.cpp cli/bench_ask.cpp cli/bench_scale.cpp cli/metrics.cpp)
# Every subcommand compiles the header-only CLI11 and nlohmann/json: built as one unity
# translation unit, they are compiled once instead of once per file (in a sanitizer build
# this was half of the build's CPU time). One unit, not batches of 6: CLI11's inline code is
# generated again in each (a cold release build: 30 CPU s as one unit, 56 as three; docs/design.md,
# "Where the time goes").
set_target_properties(heed_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# heed_serve: heed serve, the teaching page in a browser (docs/web.md): HTTP on Boost.Beast
# (header-only, in Debian's libboost-dev), one thread owning the REPL's session, the page
# embedded into the binary (nothing is served from the file system).
file(GLOB HEED_WEB_ASSETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/web/*.html
     ${CMAKE_CURRENT_SOURCE_DIR}/serve/web/*.js ${CMAKE_CURRENT_SOURCE_DIR}/serve/web/*.css
     ${CMAKE_CURRENT_SOURCE_DIR}/serve/web/*.svg)
set(HEED_WEB_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${HEED_WEB_CPP}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${HEED_WEB_ASSETS}" -DOUTPUT=${HEED_WEB_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake
  DEPENDS ${HEED_WEB_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake
  COMMENT "Embedding the page of heed serve"
  VERBATIM)
add_library(heed_serve
  serve/serve.cpp
  serve/server.cpp
  serve/routes.cpp
  serve/engine.cpp
  serve/guard.cpp
  serve/dot_svg.cpp
  ${HEED_WEB_CPP})
target_include_directories(heed_serve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/serve/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/serve)
target_link_libraries(heed_serve PUBLIC heed_repl PRIVATE heed_warnings Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
# server.cpp (Boost.Beast) stays alone: it does not compile in a unit with the others (a type
# in an anonymous namespace in a member of HttpServer::Impl: -Werror=subobject-linkage).
heed_unity_group(heed_serve app serve/serve.cpp serve/routes.cpp serve/engine.cpp serve/guard.cpp serve/dot_svg.cpp)
# ThreadSanitizer does not model std::atomic_thread_fence (gcc refuses it with -Werror=tsan).
# Asio uses one only in its "fenced blocks" around a handler, which its scheduler's mutex
# already orders (a happens-before TSan sees); under TSan the blocks are left out.
if(HEED_SANITIZE MATCHES "thread")
  target_compile_definitions(heed_serve PRIVATE BOOST_ASIO_DISABLE_FENCED_BLOCK)
endif()
target_sources(heed_cli PRIVATE cli/serve.cpp)
target_link_libraries(heed_cli PUBLIC heed_serve)
