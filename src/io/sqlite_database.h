#pragma once

#include <sqlite3.h>

#include <string>
#include <utility>

#include "hybridcat/core/result.h"

namespace hybridcat::io::detail {

/// A prepared statement; finalised on destruction.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) {
    ok_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) == SQLITE_OK;
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement() { sqlite3_finalize(stmt_); }

  bool prepared() const { return ok_; }
  void bind(int index, const std::string& text) {
    sqlite3_bind_text(stmt_, index, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  void bind(int index, std::int64_t value) { sqlite3_bind_int64(stmt_, index, value); }
  void bindReal(int index, double value) { sqlite3_bind_double(stmt_, index, value); }
  void bindNull(int index) { sqlite3_bind_null(stmt_, index); }
  /// Makes the statement ready to run again with new bindings.
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  /// SQLITE_ROW, SQLITE_DONE or an error code.
  int step() { return sqlite3_step(stmt_); }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(stmt_, column);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  bool isNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
  bool ok_ = false;
};

/// Runs SQL without results; an Error naming `what` and SQLite's message on failure.
inline Status execute(sqlite3* db, const char* sql, const std::string& what) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    return Error{ErrorCode::IoError, what + ": " + text};
  }
  return Ok{};
}

/// Abandons the open transaction after a failure. Its own outcome does not matter: SQLite
/// rolls an unfinished transaction back when the connection closes or the process dies.
inline void rollback(sqlite3* db) { sqlite3_exec(db, "ROLLBACK;", nullptr, nullptr, nullptr); }

}  // namespace hybridcat::io::detail
