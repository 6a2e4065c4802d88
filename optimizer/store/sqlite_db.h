#pragma once
/// A thin RAII layer over the sqlite3 C API: one connection, prepared statements, transactions.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shelter {

/// Thrown when SQLite reports an error; the message includes SQLite's own.
class StoreError : public std::runtime_error {
 public:
  /// Builds the error from a message.
  explicit StoreError(const std::string& message) : std::runtime_error(message) {}
};

class SqliteDb;

/// One prepared statement; bind with 1-based indices, step, read columns 0-based.
class SqliteStmt {
 public:
  /// Prepares `sql` on `db`; throws StoreError when it does not compile.
  SqliteStmt(SqliteDb& db, const std::string& sql);
  ~SqliteStmt();
  SqliteStmt(const SqliteStmt&) = delete;
  SqliteStmt& operator=(const SqliteStmt&) = delete;

  /// Binds an integer.
  SqliteStmt& bind(int i, std::int64_t v);
  /// Binds a double (NaN binds NULL).
  SqliteStmt& bind(int i, double v);
  /// Binds text.
  SqliteStmt& bind(int i, const std::string& v);
  /// Binds a blob.
  SqliteStmt& bind_blob(int i, const std::vector<unsigned char>& v);
  /// Binds NULL.
  SqliteStmt& bind_null(int i);
  /// Steps once: true when a row is available, false when done; throws on error.
  bool step();
  /// Steps to the end (for statements without rows).
  void run();
  /// Resets for another execution (bindings are kept until rebound).
  void reset();

  /// Integer column.
  std::int64_t integer(int col) const;
  /// Real column (NaN when NULL).
  double real(int col) const;
  /// Text column ("" when NULL).
  std::string text(int col) const;
  /// Blob column.
  std::vector<unsigned char> blob(int col) const;
  /// True when the column is NULL.
  bool is_null(int col) const;

 private:
  SqliteDb& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// One SQLite connection to a file (WAL, busy timeout, foreign keys on).
class SqliteDb {
 public:
  /// Opens (creating when absent) `file`; throws StoreError.
  explicit SqliteDb(const std::string& file, int busy_timeout_ms = 10000);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  /// Runs one or more statements without results.
  void exec(const std::string& sql);
  /// Rows changed by the last statement.
  int changes() const;
  /// The raw handle.
  sqlite3* handle() const { return db_; }
  /// Throws StoreError with `what` and SQLite's message when rc is an error code.
  void check(int rc, const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
};

/// BEGIN IMMEDIATE on construction; ROLLBACK unless commit() was called.
class SqliteTransaction {
 public:
  /// Starts a write transaction.
  explicit SqliteTransaction(SqliteDb& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  /// Commits the transaction.
  void commit();

 private:
  SqliteDb& db_;
  bool done_ = false;
};

}  // namespace shelter
