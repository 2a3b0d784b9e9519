// The heed database: opening (checks before SQLite touches the file), the versioned schema
// with its migrations, and the reads and writes of advice and checkpoints.
#include <fmt/format.h>
#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "heed/input_file.hpp"
#include "heed/store.hpp"
#include "heed/version.hpp"
#include "codec.hpp"
#include "sqlite.hpp"

namespace heed::store {

namespace {

namespace fs = std::filesystem;
using sql::Statement;

constexpr int kBusyTimeoutMs = 5000;

/// One migration takes the schema from `to - 1` to `to`. Version 0 is "no tables". A
/// future version appends an entry here (and never edits an old one): opening an older
/// file for writing runs the missing steps in one transaction.
struct Migration {
  int to;
  const char* sql;
};
constexpr Migration kMigrations[] = {
    {1, R"sql(
CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE advice (
  id                INTEGER PRIMARY KEY,          -- AdviceId, 1, 2, ... in the order given
  sentence          TEXT    NOT NULL,
  predicates        TEXT    NOT NULL,             -- JSON, parts by id
  constraints       TEXT    NOT NULL,             -- JSON, the pairwise form, parts by id
  weight            REAL    NOT NULL CHECK (weight > 0),
  soft              INTEGER NOT NULL CHECK (soft IN (0, 1)),
  episode           INTEGER NOT NULL,             -- training episode when given, -1 if none
  unix_ms           INTEGER NOT NULL,
  retracted         INTEGER NOT NULL DEFAULT 0 CHECK (retracted IN (0, 1)),
  retracted_episode INTEGER,
  retracted_ms      INTEGER
);
CREATE TABLE checkpoints (
  id               INTEGER PRIMARY KEY AUTOINCREMENT,
  unix_ms          INTEGER NOT NULL,
  episodes         INTEGER NOT NULL,
  method           TEXT    NOT NULL,
  hyper            TEXT    NOT NULL,              -- JSON
  rng              BLOB    NOT NULL,              -- 4 x u64, little-endian
  kb_revision      INTEGER NOT NULL,
  constraints      TEXT    NOT NULL,              -- JSON: the constraint set the tables were trained for
  constraints_hash TEXT    NOT NULL,
  parts            INTEGER NOT NULL,
  top_keys         BLOB    NOT NULL,              -- u64 x 3 per slot
  top_values       BLOB    NOT NULL,              -- f64 x parts per slot
  top_counts       BLOB    NOT NULL,              -- u32 x parts per slot
  low_contexts     INTEGER NOT NULL,
  low_classes      INTEGER NOT NULL,
  part_class       BLOB    NOT NULL,              -- u16 per part
  low_values       BLOB    NOT NULL,              -- f64
  low_counts       BLOB    NOT NULL,              -- u32
  checksum         TEXT    NOT NULL               -- FNV-1a 64 over the blobs
);
)sql"},
    // The trainer's progress with the tables (episodes since the advice, converged, the
    // violation statistics), JSON; NULL in a checkpoint written by schema version 1.
    {2, R"sql(
ALTER TABLE checkpoints ADD COLUMN trainer TEXT;
)sql"},
};
constexpr int kLatestMigration = kMigrations[std::size(kMigrations) - 1].to;
static_assert(kLatestMigration == kSchemaVersion, "add a migration for every schema version");

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Diagnostic diag(const std::string& path, std::string message) { return Diagnostic{path, 0, 0, std::move(message)}; }

bool no_write_bits(const fs::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return false;
  return (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0;
}

/// Is the file there and how large; a directory or other non-file is an error.
struct FileState {
  bool exists = false;
  std::uintmax_t size = 0;
};
Expected<FileState> file_state(const std::string& path) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) return diag(path, fmt::format("cannot examine the file: {}", ec.message()));
  if (!fs::exists(st)) return FileState{};
  // The words every reader uses (a character device: "a terminal, or a device such as /dev/zero").
  if (auto why = refused_file_kind(path, kSessionFile, false)) return diag(path, *why);
  if (!fs::is_regular_file(st)) return diag(path, "not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) return diag(path, fmt::format("cannot examine the file: {}", ec.message()));
  if (size > kSessionFile.limit) return diag(path, too_large(kSessionFile));
  return FileState{true, size};
}

/// The URI that opens `path` as an immutable database: no locks, no -wal or -shm files.
std::string immutable_uri(const std::string& path) {
  std::string uri = "file:";
  for (char c : fs::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') uri += fmt::format("%{:02X}", static_cast<unsigned char>(c));
    else uri += c;
  }
  return uri + "?immutable=1";
}

std::uint32_t be(const unsigned char* p, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

/// Looks at the 100-byte SQLite header before SQLite does: says "not an SQLite database" or
/// "truncated" in words a worker understands. The size check needs the file to be quiescent
/// (no -wal with frames), because a checkpoint in progress may write page 1 first.
std::optional<Diagnostic> check_header(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return diag(path, "cannot read the file (permission denied?)");
  std::array<unsigned char, 100> h{};
  in.read(reinterpret_cast<char*>(h.data()), static_cast<std::streamsize>(h.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  static constexpr char kMagic[] = "SQLite format 3";
  if (got < 16 || std::memcmp(h.data(), kMagic, 16) != 0)
    return diag(path, "not a heed database: it is not an SQLite database at all (heed leaves it untouched)");
  if (got < 100) return diag(path, fmt::format("the database is truncated: only {} bytes", size));
  std::uint32_t page = be(&h[16], 2);
  if (page == 1) page = 65536;
  const std::uint32_t pages = be(&h[28], 4);
  const bool size_valid = be(&h[24], 4) == be(&h[92], 4) && pages != 0;
  std::error_code ec;
  const auto wal = fs::file_size(path + "-wal", ec);
  const bool quiescent = ec || wal == 0;
  if (quiescent && size_valid && size < std::uintmax_t{pages} * page)
    return diag(path, fmt::format("the database is truncated: the file has {} bytes, its header says {} pages of {} bytes",
                                  size, pages, page));
  if (quiescent && size % page != 0)
    return diag(path, fmt::format("the database is truncated: {} bytes is not a whole number of {}-byte pages", size, page));
  return std::nullopt;
}

}  // namespace

std::uint64_t constraints_fingerprint(const std::vector<Constraint>& cs) {
  std::uint64_t h = codec::fnv1a("constraints");
  for (const auto& c : cs) {
    const std::string s = fmt::format("{}|{}|{}|{}|{}|{}|{:a}|{};", static_cast<int>(c.level), c.before, c.after, c.part,
                                      static_cast<int>(c.p), static_cast<int>(c.q), c.weight, c.soft ? 1 : 0);
    h = codec::fnv1a(s, h);
  }
  return h;
}

std::string text_hash(std::string_view text) { return codec::hex64(codec::fnv1a(text)); }
std::string assembly_hash(const Assembly& a) { return text_hash(to_toml(a)); }

struct Database::Impl {
  std::string path;
  sql::Connection conn;
  Assembly assembly;
  std::string hash;
  SessionSettings settings;
  int version = 0;
  std::int64_t created_ms = 0;
  bool read_only = false;
  bool created = false;

  sqlite3* db() const { return conn.get(); }
  Diagnostic fail(int rc, std::string_view doing) const { return sql::error(path, rc, db(), doing); }

  std::optional<Diagnostic> exec(const char* s, std::string_view doing) {
    const int rc = sql::exec(db(), s);
    if (rc != SQLITE_OK) return fail(rc, doing);
    return std::nullopt;
  }
  Expected<std::int64_t> pragma_int(const char* name) const {
    Statement st;
    int rc = Statement::prepare(db(), fmt::format("PRAGMA {}", name), st);
    if (rc != SQLITE_OK) return fail(rc, "cannot read the database");
    rc = st.step();
    if (rc != SQLITE_ROW) return fail(rc, "cannot read the database");
    return st.int64(0);
  }
  std::optional<Diagnostic> set_meta(const std::map<std::string, std::string>& kv) {
    Statement st;
    int rc = Statement::prepare(db(), "INSERT INTO meta(key, value) VALUES (?1, ?2) "
                                      "ON CONFLICT(key) DO UPDATE SET value = excluded.value", st);
    if (rc != SQLITE_OK) return fail(rc, "cannot write the session settings");
    for (const auto& [k, v] : kv) {
      st.bind(1, k).bind(2, v);
      rc = st.step();
      if (rc != SQLITE_DONE) return fail(rc, "cannot write the session settings");
      st.reset();
    }
    return std::nullopt;
  }
  std::map<std::string, std::string> settings_meta(const SessionSettings& s) const {
    return {{"method", std::string(learn::to_string(s.method))},
            {"hyper", codec::hyper_text(s.hyper)},
            {"seed", std::to_string(s.seed)}};
  }

  /// Runs the migrations after `from`, in the caller's transaction.
  std::optional<Diagnostic> migrate(int from) {
    for (const auto& m : kMigrations) {
      if (m.to <= from) continue;
      if (auto e = exec(m.sql, fmt::format("cannot migrate the schema to version {}", m.to))) return e;
      if (auto e = exec(fmt::format("PRAGMA user_version = {}", m.to).c_str(), "cannot migrate the schema")) return e;
      if (auto e = set_meta({{"schema_version", std::to_string(m.to)}})) return e;
    }
    return std::nullopt;
  }

  std::optional<Diagnostic> connect(Mode mode, bool& immutable);
  Expected<std::int64_t> application_id(bool writing, bool immutable);
  std::optional<Diagnostic> open_connected(Mode mode, bool compare, bool immutable, const Assembly* given,
                                           const SessionSettings* fresh);
  std::optional<Diagnostic> upgrade_and_check(bool writing);

  std::optional<Diagnostic> create(const Assembly& a, const SessionSettings& s) {
    // WAL is a property of the file and has to be chosen outside a transaction.
    if (auto e = exec("PRAGMA journal_mode = WAL", "cannot switch the new database to WAL mode")) return e;
    sql::Transaction tx(db());
    int rc = tx.begin();
    if (rc != SQLITE_OK) return fail(rc, "cannot create the database");
    if (auto e = exec(fmt::format("PRAGMA application_id = {}", kApplicationId).c_str(), "cannot create the database"))
      return e;
    if (auto e = migrate(0)) return e;
    const std::string toml = to_toml(a);
    auto kv = settings_meta(s);
    kv.insert({{"application", "heed"},
               {"heed_version", std::string(kVersion)},
               {"created_ms", std::to_string(now_ms())},
               {"assembly_name", a.name},
               {"assembly_toml", toml},
               {"assembly_hash", text_hash(toml)}});
    if (auto e = set_meta(kv)) return e;
    rc = tx.commit();
    if (rc != SQLITE_OK) return fail(rc, "cannot create the database");
    return std::nullopt;
  }

  std::optional<Diagnostic> load_meta() {
    Statement st;
    int rc = Statement::prepare(db(), "SELECT key, value FROM meta", st);
    if (rc != SQLITE_OK) return fail(rc, "cannot read the session settings");
    std::map<std::string, std::string> kv;
    while ((rc = st.step()) == SQLITE_ROW) kv[st.text(0)] = st.text(1);
    if (rc != SQLITE_DONE) return fail(rc, "cannot read the session settings");
    for (const char* k : {"schema_version", "assembly_toml", "assembly_hash", "created_ms", "method", "hyper", "seed"})
      if (!kv.contains(k)) return diag(path, fmt::format("the database is damaged: its meta table lacks '{}'", k));
    if (kv["schema_version"] != std::to_string(version))
      return diag(path, fmt::format("the database is damaged: meta says schema version {}, the header {}",
                                    kv["schema_version"], version));
    if (text_hash(kv["assembly_toml"]) != kv["assembly_hash"])
      return diag(path, "the database is damaged: the stored assembly does not match its hash");
    hash = kv["assembly_hash"];
    auto a = parse_assembly(kv["assembly_toml"], path + " (stored assembly)");
    if (!a) return diag(path, fmt::format("the stored assembly does not load: {}", format_as(a.error())));
    assembly = std::move(a).value();
    auto m = learn::parse_method(kv["method"]);
    if (!m) return diag(path, fmt::format("the database is damaged: unknown method '{}'", kv["method"]));
    settings.method = *m;
    auto h = codec::parse_hyper(kv["hyper"]);
    if (!h) return diag(path, fmt::format("the database is damaged: hyperparameters: {}", h.error().message));
    settings.hyper = *h;
    try {
      settings.seed = std::stoull(kv["seed"]);
      created_ms = std::stoll(kv["created_ms"]);
    } catch (const std::exception&) {
      return diag(path, "the database is damaged: a number in its meta table does not parse");
    }
    return std::nullopt;
  }
};

Database::Database(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;
Database::~Database() = default;

const std::string& Database::path() const { return impl_->path; }
const Assembly& Database::assembly() const { return impl_->assembly; }
const std::string& Database::assembly_hash() const { return impl_->hash; }
const SessionSettings& Database::settings() const { return impl_->settings; }
int Database::schema_version() const { return impl_->version; }
std::int64_t Database::created_ms() const { return impl_->created_ms; }
bool Database::read_only() const { return impl_->read_only; }
bool Database::created() const { return impl_->created; }

namespace {

fs::path directory_of(const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

/// Respects a write-protected file or directory even when running as root: the worker marked
/// it so. SQLite in WAL mode also needs to create FILE-wal and FILE-shm.
std::optional<Diagnostic> check_can_write(const std::string& path, bool exists) {
  const fs::path dir = directory_of(path);
  if (exists && (no_write_bits(path) || ::access(path.c_str(), W_OK) != 0))
    return diag(path, "the file is read-only: heed cannot record the session in it (heed plan can still read it)");
  std::error_code dir_ec;
  if (!fs::exists(dir, dir_ec))
    return diag(path, fmt::format("the directory {} does not exist: heed cannot create the session there", dir.string()));
  if (!fs::is_directory(dir, dir_ec))
    return diag(path, fmt::format("{} is not a directory: heed cannot create the session there", dir.string()));
  if (no_write_bits(dir) || ::access(dir.c_str(), W_OK) != 0)
    return diag(path, fmt::format("the directory {} is read-only: heed cannot {} the session there", dir.string(),
                                  exists ? "record" : "create"));
  return std::nullopt;
}

/// What open() decided from the file before SQLite sees it.
struct Plan {
  Mode mode;            ///< ReadOnly, ReadWrite or Create
  bool compare = true;  ///< compare a given assembly with the stored one
  bool exists = false;
};

Expected<Plan> plan_open(const std::string& path, Mode mode, const Assembly* assembly, const SessionSettings* settings) {
  auto state = file_state(path);
  if (!state) return state.error();
  const bool empty = !state->exists || state->size == 0;
  Plan plan{mode, mode != Mode::Resume, state->exists};
  if (mode == Mode::OpenOrCreate || mode == Mode::Resume) plan.mode = empty ? Mode::Create : Mode::ReadWrite;
  if (plan.mode == Mode::Create && !empty)
    return diag(path, "the file already exists and is not empty: heed never overwrites a file (choose a new name)");
  if (plan.mode != Mode::Create && !state->exists) return diag(path, "no such file");
  if (plan.mode != Mode::Create && state->size == 0) return diag(path, "the file is empty: it holds no heed session");
  if (plan.mode == Mode::Create && (assembly == nullptr || settings == nullptr))
    return diag(path, "internal error: creating a database needs the assembly and the settings");
  if (state->exists && state->size > 0)
    if (auto e = check_header(path, state->size)) return *e;
  if (plan.mode != Mode::ReadOnly)
    if (auto e = check_can_write(path, state->exists)) return *e;
  return plan;
}

/// Removes a database file this process made, with SQLite's files beside it.
void remove_made_file(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"-wal", "-shm", "-journal", ""}) fs::remove(path + suffix, ec);
}

}  // namespace

/// Connects: a read-only open without FILE-wal reads the file as immutable (see the comment
/// in open_existing); otherwise an ordinary connection, which for Create may make the file.
std::optional<Diagnostic> Database::Impl::connect(Mode mode, bool& immutable) {
  const bool writing = mode != Mode::ReadOnly;
  // A WAL database opened by an ordinary read-only connection makes FILE-wal and FILE-shm
  // and leaves them behind (a reader cannot checkpoint, so it never deletes them). Without
  // FILE-wal no writer is connected (a writer keeps it while it runs) and every committed
  // transaction is in the file itself: read it as immutable, which creates nothing. With
  // FILE-wal (heed --db running) read through the WAL as usual: its files exist already.
  std::error_code wal_ec;
  immutable = !writing && !fs::exists(path + "-wal", wal_ec) && !wal_ec;
  sqlite3* raw = nullptr;
  int rc = SQLITE_OK;
  if (immutable) {
    rc = sqlite3_open_v2(immutable_uri(path).c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOFOLLOW,
                         nullptr);
  } else {
    int flags = writing ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
    if (mode == Mode::Create) flags |= SQLITE_OPEN_CREATE;
    rc = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_NOFOLLOW, nullptr);
  }
  conn = sql::Connection(raw);
  if (rc != SQLITE_OK) return fail(rc, "cannot open the database");
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);
  if (writing && sqlite3_db_readonly(raw, "main") == 1)
    return diag(path, "the file is read-only: heed cannot record the session in it (heed plan can still read it)");
  return std::nullopt;
}

/// PRAGMA application_id, and the reconnection a read-only directory may need for it.
Expected<std::int64_t> Database::Impl::application_id(bool writing, bool immutable) {
  auto app = pragma_int("application_id");
  if (!app && !writing && !immutable && ::access(directory_of(path).c_str(), W_OK) != 0) {
    // A read-only directory holding a WAL database without its -shm file: read it as
    // immutable (nobody can be writing it: a writer would have created FILE-wal there).
    std::error_code ec;
    if (!fs::exists(path + "-wal", ec)) {
      sqlite3* raw = nullptr;
      const int rc = sqlite3_open_v2(immutable_uri(path).c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
      conn = sql::Connection(raw);
      if (rc != SQLITE_OK) return fail(rc, "cannot open the database");
      sqlite3_extended_result_codes(raw, 1);
      app = pragma_int("application_id");
    }
  }
  return app;
}

/// After connecting: creates, refuses or migrates by what the file holds, checks it, reads
/// its settings and compares the assembly.
std::optional<Diagnostic> Database::Impl::open_connected(Mode mode, bool compare, bool immutable, const Assembly* given,
                                                         const SessionSettings* fresh) {
  const bool writing = mode != Mode::ReadOnly;
  auto app = application_id(writing, immutable);
  if (!app) return app.error();
  auto ver = pragma_int("user_version");
  if (!ver) return ver.error();
  auto tables = pragma_int("schema_version");  // changes with every CREATE: 0 = no tables ever
  if (!tables) return tables.error();

  const bool blank = *app == 0 && *ver == 0 && *tables == 0;
  if (mode == Mode::Create || (blank && writing && given != nullptr && fresh != nullptr)) {
    // A new file, or an SQLite file without a single table (a creation killed before its
    // first commit): nothing can be lost by initialising it.
    if (!blank) return diag(path, "the file already exists and is not empty: heed never overwrites a file (choose a new name)");
    if (auto e = create(*given, *fresh)) return e;
    created = true;
    ver = kSchemaVersion;
  } else if (blank) {
    return diag(path, "the file is an empty SQLite database: it holds no heed session");
  } else if (*app != kApplicationId) {
    return diag(path, fmt::format("not a heed database: it is an SQLite database of another program (application id "
                                  "0x{:08x}); heed leaves it untouched", static_cast<std::uint32_t>(*app)));
  }
  version = static_cast<int>(*ver);
  if (version > kSchemaVersion)
    return diag(path, fmt::format("the database has schema version {}, newer than this heed ({}) understands (version {}): "
                                  "use a newer heed", version, kVersion, kSchemaVersion));
  if (version < 1) return diag(path, "the database is damaged: a heed database without a schema version");
  if (auto e = upgrade_and_check(writing)) return e;
  if (auto e = load_meta()) return e;
  if (given != nullptr && !created && compare) {
    const std::string mine = store::assembly_hash(*given);
    if (mine != hash)
      return diag(path, fmt::format("the database was made for another assembly: '{}' (hash {}), not '{}' (hash {})",
                                    assembly.name, hash, given->name, mine));
  }
  return std::nullopt;
}

/// An older file is read as it is (version 1 lacks only the trainer's progress), and migrated
/// when it is opened for writing. The whole file is checked where a session is resumed for
/// writing; a read-only open (every poll of heed plan) reads only what it needs, and what it
/// reads is checked: the checkpoint by its checksum, the advice as it is parsed, the pages by
/// SQLite.
std::optional<Diagnostic> Database::Impl::upgrade_and_check(bool writing) {
  if (version < kSchemaVersion && writing) {
    sql::Transaction tx(db());
    int rc = tx.begin();
    if (rc != SQLITE_OK) return fail(rc, "cannot migrate the database");
    if (auto e = migrate(version)) return e;
    rc = tx.commit();
    if (rc != SQLITE_OK) return fail(rc, "cannot migrate the database");
    version = kSchemaVersion;
  }
  if (!created && writing) {
    Statement st;
    int rc = Statement::prepare(db(), "PRAGMA quick_check", st);
    if (rc != SQLITE_OK) return fail(rc, "cannot check the database");
    rc = st.step();
    if (rc != SQLITE_ROW) return fail(rc, "cannot check the database");
    if (st.text(0) != "ok") return diag(path, fmt::format("the database is corrupted: {}", st.text(0)));
  }
  if (writing) {
    if (auto e = exec("PRAGMA journal_mode = WAL", "cannot switch the database to WAL mode")) return e;
    if (auto e = exec("PRAGMA synchronous = FULL", "cannot configure the database")) return e;
  }
  return std::nullopt;
}

std::optional<Diagnostic> Database::check(const std::string& path, Mode mode, const Assembly* assembly,
                                          const SessionSettings* settings) {
  try {
    auto plan = plan_open(path, mode, assembly, settings);
    if (!plan) return plan.error();
    return std::nullopt;
  } catch (const std::exception& e) {
    return diag(path, fmt::format("cannot examine the file: {}", e.what()));
  }
}

Expected<Database> Database::open(const std::string& path, Mode mode, const Assembly* assembly,
                                  const SessionSettings* settings) {
  bool made_file = false;
  try {
    auto plan = plan_open(path, mode, assembly, settings);
    if (!plan) return plan.error();
    if (plan->mode == Mode::Create && !plan->exists) {
      // This process makes the file, or nobody does: O_EXCL, so that a creation that fails
      // removes only what it made (a full disk must not leave a file behind).
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
      if (fd < 0 && errno == EEXIST)
        return diag(path, "the file was created by another program meanwhile: heed never overwrites a file (choose a new name)");
      if (fd < 0) return diag(path, fmt::format("cannot create the file: {}", std::strerror(errno)));
      ::close(fd);
      made_file = true;
    }
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    impl->read_only = plan->mode == Mode::ReadOnly;
    bool immutable = false;
    std::optional<Diagnostic> e = impl->connect(plan->mode, immutable);
    if (!e) e = impl->open_connected(plan->mode, plan->compare, immutable, assembly, settings);
    if (e) {
      impl.reset();  // closes the connection before its files are removed
      if (made_file) remove_made_file(path);
      return *e;
    }
    return Database(std::move(impl));
  } catch (const std::bad_alloc&) {
    if (made_file) remove_made_file(path);
    return diag(path, "out of memory");
  } catch (const std::exception& e) {
    if (made_file) remove_made_file(path);
    return diag(path, fmt::format("cannot open the database: {}", e.what()));
  }
}

Expected<std::vector<Advice>> Database::advice() const {
  const auto& p = impl_->path;
  try {
    Statement st;
    int rc = Statement::prepare(impl_->db(),
                                "SELECT id, sentence, predicates, constraints, weight, soft, episode, unix_ms, retracted "
                                "FROM advice ORDER BY id",
                                st);
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot read the advice");
    std::vector<Advice> out;
    while ((rc = st.step()) == SQLITE_ROW) {
      Advice a;
      const std::int64_t id = st.int64(0);
      if (id <= 0 || id > std::int64_t{UINT32_MAX}) return diag(p, fmt::format("the database is damaged: advice id {}", id));
      a.id = static_cast<AdviceId>(id);
      a.text = st.text(1);
      auto preds = codec::parse_predicates(impl_->assembly, st.text(2), &a.free);
      if (!preds) return diag(p, fmt::format("the database is damaged: advice {}: {}", id, preds.error().message));
      a.predicates = std::move(preds).value();
      auto cs = codec::parse_constraints(impl_->assembly, st.text(3));
      if (!cs) return diag(p, fmt::format("the database is damaged: advice {}: {}", id, cs.error().message));
      a.constraints = std::move(cs).value();
      a.weight = st.real(4);
      a.soft = st.int64(5) != 0;
      a.episode = st.int64(6);
      a.unix_ms = st.int64(7);
      a.retracted = st.int64(8) != 0;
      out.push_back(std::move(a));
    }
    if (rc != SQLITE_DONE) return impl_->fail(rc, "cannot read the advice");
    return out;
  } catch (const std::exception& e) {
    return diag(p, fmt::format("cannot read the advice: {}", e.what()));
  }
}

std::optional<Diagnostic> Database::restore_into(KnowledgeBase& kb) const {
  auto list = advice();
  if (!list) return list.error();
  for (auto& a : *list) kb.restore(std::move(a));
  return std::nullopt;
}

std::optional<Diagnostic> Database::add_advice(const Advice& a) {
  if (impl_->read_only) return diag(impl_->path, "opened read-only");
  try {
    Statement st;
    int rc = Statement::prepare(impl_->db(),
                                "INSERT INTO advice(id, sentence, predicates, constraints, weight, soft, episode, unix_ms, "
                                "retracted) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)",
                                st);
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot record the advice");
    st.bind(1, std::int64_t{a.id})
        .bind(2, a.text)
        .bind(3, codec::predicates_text(impl_->assembly, a.predicates, a.free))
        .bind(4, codec::constraints_text(impl_->assembly, a.constraints))
        .bind(5, a.weight)
        .bind(6, std::int64_t{a.soft ? 1 : 0})
        .bind(7, a.episode)
        .bind(8, a.unix_ms)
        .bind(9, std::int64_t{a.retracted ? 1 : 0});
    rc = st.step();  // autocommit: durable (synchronous=FULL) when step returns
    if (rc != SQLITE_DONE) return impl_->fail(rc, "cannot record the advice");
    return std::nullopt;
  } catch (const std::exception& e) {
    return diag(impl_->path, fmt::format("cannot record the advice: {}", e.what()));
  }
}

std::optional<Diagnostic> Database::retract_advice(AdviceId id, std::int64_t episode) {
  if (impl_->read_only) return diag(impl_->path, "opened read-only");
  Statement st;
  int rc = Statement::prepare(impl_->db(),
                              "UPDATE advice SET retracted = 1, retracted_episode = ?2, retracted_ms = ?3 "
                              "WHERE id = ?1 AND retracted = 0",
                              st);
  if (rc != SQLITE_OK) return impl_->fail(rc, "cannot record the retraction");
  st.bind(1, std::int64_t{id}).bind(2, episode).bind(3, now_ms());
  rc = st.step();
  if (rc != SQLITE_DONE) return impl_->fail(rc, "cannot record the retraction");
  if (sqlite3_changes(impl_->db()) != 1) return diag(impl_->path, fmt::format("there is no advice {} in force in the file", id));
  return std::nullopt;
}

namespace {

std::uint64_t blob_checksum(const std::array<std::string, 7>& blobs) {
  std::uint64_t h = codec::fnv1a("checkpoint");
  for (const auto& b : blobs) {
    h = codec::fnv1a(std::to_string(b.size()), h);
    h = codec::fnv1a(b, h);
  }
  return h;
}

/// Every column a restore depends on, as they are stored (numbers as decimal text).
struct CheckpointColumns {
  std::int64_t episodes = 0;
  std::string method, hyper;
  std::int64_t kb_revision = 0;
  std::string constraints, constraints_hash;
  std::int64_t parts = 0, low_contexts = 0, low_classes = 0;
};

/// The checkpoint's checksum: "3:" and FNV-1a 64 over every column that restoring reads,
/// the trainer's progress included. Older checkpoints: "2:" (every column but the progress,
/// which they lack), or plain hex over the blobs only (see blob_checksum).
std::string checkpoint_checksum(const CheckpointColumns& c, const std::array<std::string, 7>& blobs,
                                const std::optional<std::string>& trainer) {
  std::uint64_t h = blob_checksum(blobs);
  for (const std::string& field : {std::to_string(c.episodes), c.method, c.hyper, std::to_string(c.kb_revision),
                                   c.constraints, c.constraints_hash, std::to_string(c.parts),
                                   std::to_string(c.low_contexts), std::to_string(c.low_classes)}) {
    h = codec::fnv1a(std::to_string(field.size()), h);
    h = codec::fnv1a(field, h);
  }
  if (!trainer) return "2:" + codec::hex64(h);
  h = codec::fnv1a(std::to_string(trainer->size()), h);
  h = codec::fnv1a(*trainer, h);
  return "3:" + codec::hex64(h);
}

std::optional<Diagnostic> insert_checkpoint(Database::Impl& d, const Checkpoint& c) {
  const auto& s = c.state;
  std::vector<std::uint64_t> rng(s.rng.begin(), s.rng.end());
  const std::array<std::string, 7> blobs = {codec::encode(rng),          codec::encode(s.top_keys),
                                            codec::encode(s.top_values), codec::encode(s.top_counts),
                                            codec::encode(s.part_class), codec::encode(s.low_values),
                                            codec::encode(s.low_counts)};
  const CheckpointColumns cols{static_cast<std::int64_t>(s.episodes),
                              std::string(learn::to_string(s.method)),
                              codec::hyper_text(s.hyper),
                              static_cast<std::int64_t>(c.kb_revision),
                              codec::constraints_text(d.assembly, c.constraints),
                              codec::hex64(constraints_fingerprint(c.constraints)),
                              std::int64_t{s.parts},
                              std::int64_t{s.low_contexts},
                              std::int64_t{s.low_classes}};
  std::optional<std::string> trainer;
  if (c.progress) trainer = codec::progress_text(*c.progress);
  Statement st;
  int rc = Statement::prepare(
      d.db(),
      "INSERT INTO checkpoints(unix_ms, episodes, method, hyper, rng, kb_revision, constraints, constraints_hash, parts, "
      "top_keys, top_values, top_counts, low_contexts, low_classes, part_class, low_values, low_counts, checksum, "
      "trainer) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19)",
      st);
  if (rc != SQLITE_OK) return d.fail(rc, "cannot write the checkpoint");
  st.bind(1, c.unix_ms != 0 ? c.unix_ms : now_ms())
      .bind(2, cols.episodes)
      .bind(3, cols.method)
      .bind(4, cols.hyper)
      .bind_blob(5, blobs[0])
      .bind(6, cols.kb_revision)
      .bind(7, cols.constraints)
      .bind(8, cols.constraints_hash)
      .bind(9, cols.parts)
      .bind_blob(10, blobs[1])
      .bind_blob(11, blobs[2])
      .bind_blob(12, blobs[3])
      .bind(13, cols.low_contexts)
      .bind(14, cols.low_classes)
      .bind_blob(15, blobs[4])
      .bind_blob(16, blobs[5])
      .bind_blob(17, blobs[6])
      .bind(18, checkpoint_checksum(cols, blobs, trainer));
  if (trainer) st.bind(19, *trainer);
  else st.bind_null(19);
  rc = st.step();
  if (rc != SQLITE_DONE) return d.fail(rc, "cannot write the checkpoint");
  // Only the newest checkpoint is kept: the tables are large and the history is the advice.
  if (auto e = d.exec("DELETE FROM checkpoints WHERE id < (SELECT max(id) FROM checkpoints)", "cannot write the checkpoint"))
    return e;
  return std::nullopt;
}

}  // namespace

std::optional<Diagnostic> Database::save_checkpoint(const Checkpoint& c) {
  if (impl_->read_only) return diag(impl_->path, "opened read-only");
  try {
    sql::Transaction tx(impl_->db());
    int rc = tx.begin();
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot write the checkpoint");
    if (auto e = insert_checkpoint(*impl_, c)) return e;
    rc = tx.commit();
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot write the checkpoint");
    return std::nullopt;
  } catch (const std::exception& e) {
    return diag(impl_->path, fmt::format("cannot write the checkpoint: {}", e.what()));
  }
}

std::optional<Diagnostic> Database::replace_session(const std::vector<Advice>& advice, const std::optional<Checkpoint>& c,
                                                    const SessionSettings& settings) {
  if (impl_->read_only) return diag(impl_->path, "opened read-only");
  try {
    sql::Transaction tx(impl_->db());
    int rc = tx.begin();
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot replace the session");
    if (auto e = impl_->exec("DELETE FROM advice; DELETE FROM checkpoints;", "cannot replace the session")) return e;
    for (const auto& a : advice) {
      if (auto e = add_advice(a)) return e;
      if (a.retracted) {
        Statement st;
        rc = Statement::prepare(impl_->db(), "UPDATE advice SET retracted_ms = ?2 WHERE id = ?1", st);
        if (rc != SQLITE_OK) return impl_->fail(rc, "cannot replace the session");
        st.bind(1, std::int64_t{a.id}).bind(2, now_ms());
        if ((rc = st.step()) != SQLITE_DONE) return impl_->fail(rc, "cannot replace the session");
      }
    }
    if (c)
      if (auto e = insert_checkpoint(*impl_, *c)) return e;
    if (auto e = impl_->set_meta(impl_->settings_meta(settings))) return e;
    rc = tx.commit();
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot replace the session");
    impl_->settings = settings;
    return std::nullopt;
  } catch (const std::exception& e) {
    return diag(impl_->path, fmt::format("cannot replace the session: {}", e.what()));
  }
}

Expected<std::optional<Checkpoint>> Database::checkpoint() const {
  const auto& p = impl_->path;
  try {
    Statement st;
    int rc = Statement::prepare(
        impl_->db(),
        "SELECT id, unix_ms, episodes, method, hyper, rng, kb_revision, constraints, constraints_hash, parts, top_keys, "
        "top_values, top_counts, low_contexts, low_classes, part_class, low_values, low_counts, checksum, " +
            std::string(impl_->version >= 2 ? "trainer" : "NULL") + " FROM checkpoints ORDER BY id DESC LIMIT 1",
        st);
    if (rc != SQLITE_OK) return impl_->fail(rc, "cannot read the checkpoint");
    rc = st.step();
    if (rc == SQLITE_DONE) return std::optional<Checkpoint>{};
    if (rc != SQLITE_ROW) return impl_->fail(rc, "cannot read the checkpoint");
    auto damaged = [&](std::string what) { return diag(p, fmt::format("the database is damaged: checkpoint: {}", what)); };
    const std::array<std::string, 7> blobs = {st.blob(5),  st.blob(10), st.blob(11), st.blob(12),
                                              st.blob(15), st.blob(16), st.blob(17)};
    // Checked before anything is read: every column a restore depends on.
    const CheckpointColumns cols{st.int64(2), st.text(3),  st.text(4),  st.int64(6), st.text(7),
                                 st.text(8),  st.int64(9), st.int64(13), st.int64(14)};
    const std::string stored = st.text(18);
    std::optional<std::string> trainer;
    if (!st.is_null(19)) trainer = st.text(19);
    // Written before the checksum covered every column (plain hex), or before the progress
    // was stored ("2:"): a checkpoint with a progress has "3:".
    const bool legacy = stored.rfind("2:", 0) != 0 && stored.rfind("3:", 0) != 0;
    if (trainer && stored.rfind("3:", 0) != 0) return damaged("the trainer's progress is not covered by the checksum");
    if (legacy ? codec::hex64(blob_checksum(blobs)) != stored : checkpoint_checksum(cols, blobs, trainer) != stored)
      return damaged("the tables do not match their checksum");
    if (cols.episodes < 0 || cols.parts < 0 || cols.parts > 100000 || cols.low_contexts < 0 ||
        cols.low_contexts > UINT32_MAX || cols.low_classes < 0 || cols.low_classes > UINT32_MAX)
      return damaged("a size is out of range");
    Checkpoint c;
    c.id = st.int64(0);
    c.unix_ms = st.int64(1);
    auto& s = c.state;
    s.episodes = static_cast<std::uint64_t>(st.int64(2));
    auto m = learn::parse_method(st.text(3));
    if (!m) return damaged(fmt::format("unknown method '{}'", st.text(3)));
    s.method = *m;
    auto h = codec::parse_hyper(st.text(4));
    if (!h) return damaged(h.error().message);
    s.hyper = *h;
    std::vector<std::uint64_t> rng;
    if (!codec::decode(blobs[0], rng) || rng.size() != 4) return damaged("bad random engine state");
    std::copy(rng.begin(), rng.end(), s.rng.begin());
    c.kb_revision = static_cast<std::uint64_t>(st.int64(6));
    auto cs = codec::parse_constraints(impl_->assembly, st.text(7));
    if (!cs) return damaged(cs.error().message);
    c.constraints = std::move(cs).value();
    c.constraints_hash = constraints_fingerprint(c.constraints);
    if (codec::hex64(c.constraints_hash) != st.text(8)) return damaged("the constraints do not match their hash");
    s.parts = static_cast<std::uint32_t>(st.int64(9));
    s.low_contexts = static_cast<std::uint32_t>(st.int64(13));
    s.low_classes = static_cast<std::uint32_t>(st.int64(14));
    if (!codec::decode(blobs[1], s.top_keys) || !codec::decode(blobs[2], s.top_values) ||
        !codec::decode(blobs[3], s.top_counts) || !codec::decode(blobs[4], s.part_class) ||
        !codec::decode(blobs[5], s.low_values) || !codec::decode(blobs[6], s.low_counts))
      return damaged("a table has a size that is not a whole number of entries");
    if (trainer) {
      auto pr = codec::parse_progress(*trainer);
      if (!pr) return damaged(fmt::format("the trainer's progress: {}", pr.error().message));
      if (pr->episodes_since_advice > s.episodes) return damaged("more episodes since the advice than episodes");
      c.progress = std::move(pr).value();
    }
    return std::optional<Checkpoint>{std::move(c)};
  } catch (const std::exception& e) {
    return diag(p, fmt::format("cannot read the checkpoint: {}", e.what()));
  }
}

Checkpoint make_checkpoint(const learn::Learner& learner, std::uint64_t kb_revision,
                           std::optional<learn::TrainingProgress> progress) {
  Checkpoint c;
  c.progress = std::move(progress);
  c.state = learner.export_state();
  c.constraints = learner.constraints();
  c.constraints_hash = constraints_fingerprint(c.constraints);
  c.kb_revision = kb_revision;
  c.unix_ms = now_ms();
  return c;
}

std::optional<learn::TrainingProgress> resume_progress(const std::optional<Checkpoint>& checkpoint,
                                                       const std::vector<Constraint>& current) {
  if (!checkpoint || !checkpoint->progress) return std::nullopt;
  auto p = *checkpoint->progress;
  if (constraints_fingerprint(current) != checkpoint->constraints_hash) p.advised();
  return p;
}

}  // namespace heed::store
