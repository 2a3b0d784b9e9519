// heed serve: the teaching page in a browser (docs/web.md). The options are the REPL's
// (assembly, method, seed, pace, budget, db) and where to listen.
#include <memory>

#include "common.hpp"
#include "serve/serve.hpp"

namespace heed::cli {

Runner register_serve(CLI::App& app) {
  auto o = std::make_shared<serve::ServeOptions>();
  add_assembly_option(app, o->session.assembly);
  app.add_option("-m,--method", o->session.method, "Learning method: irl-pbrs, irl-fb, irl-fbws or improved")
      ->capture_default_str();
  add_physics_option(app, o->session.physics);
  add_number(app, "-s,--seed", o->session.seed, "Seed of every random draw", std::uint64_t{0}, UINT64_MAX)
      ->capture_default_str();
  add_pace_option(app, o->session.pace);
  add_number(app, "--budget", o->session.budget, "Episodes after advice before an unconverged trainer idles (0 = never)",
             std::size_t{0}, std::size_t{1'000'000'000})
      ->capture_default_str();
  app.add_option("--db", o->session.db, "Keep the session in this SQLite database: created if missing, resumed if it exists");
  app.add_option("--host", o->host,
                 "Address to listen on; any but a loopback address (127.0.0.1, ::1, localhost) needs the access token")
      ->capture_default_str();
  add_number(app, "--port", o->port, "Port to listen on (0: a free one, printed)", 0U, 65535U)->capture_default_str();
  add_number(app, "--rate", o->rate, "Requests a second from one client address, on average", 0.01, 1e6)
      ->capture_default_str();
  app.add_flag("--require-token", o->require_token, "Ask for the access token on a loopback address too");
  return [o, &app](Io& io) {
    o->session.assembly_given = app.count("--assembly") > 0;
    o->session.method_given = app.count("--method") > 0;
    o->session.physics_given = app.count("--physics") > 0;
    o->session.seed_given = app.count("--seed") > 0;
    o->session.source = "<browser>";
    return serve::run_serve(*o, io.out, io.err);
  };
}

}  // namespace heed::cli
