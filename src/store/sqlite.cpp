#include "sqlite.hpp"

#include <fmt/format.h>

namespace heed::store::sql {

std::string explain(int rc, sqlite3* db) {
  const int primary = rc & 0xff;
  const char* detail = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  switch (primary) {
    case SQLITE_NOTADB: return "not an SQLite database (or an encrypted one)";
    case SQLITE_CORRUPT: return fmt::format("the database is corrupted ({})", detail);
    case SQLITE_READONLY: return fmt::format("the file is read-only ({})", detail);
    case SQLITE_CANTOPEN: return fmt::format("cannot open the file or its -wal/-shm companions ({})", detail);
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return "another process holds the database locked for too long";
    case SQLITE_FULL: return "the disk is full";
    case SQLITE_IOERR:
      if (rc == SQLITE_IOERR_SHORT_READ) return "the file is truncated (a read ran past its end)";
      return fmt::format("input/output error ({})", detail);
    case SQLITE_PERM: return "permission denied";
    case SQLITE_NOMEM: return "out of memory";
    default: return detail;
  }
}

Diagnostic error(const std::string& path, int rc, sqlite3* db, std::string_view doing) {
  return Diagnostic{path, 0, 0, fmt::format("{}: {}", doing, explain(rc, db))};
}

int Statement::prepare(sqlite3* db, std::string_view sql, Statement& out) {
  sqlite3_stmt* st = nullptr;
  const int rc = sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &st, nullptr);
  if (rc != SQLITE_OK) {
    if (st != nullptr) sqlite3_finalize(st);
    return rc;
  }
  out = Statement();
  out.st_ = st;
  return rc;
}

int exec(sqlite3* db, const char* sql) { return sqlite3_exec(db, sql, nullptr, nullptr, nullptr); }

}  // namespace heed::store::sql
