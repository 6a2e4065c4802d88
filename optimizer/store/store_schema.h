#pragma once
/// The store's schema as an ordered list of migrations, tracked by PRAGMA user_version.
#include <string>

#include "store/sqlite_db.h"

namespace shelter {

/// Schema version this program writes.
int store_schema_version();

/// Brings the database to store_schema_version(), one migration per transaction; throws
/// StoreError when the file is newer than this program.
void migrate_store(SqliteDb& db);

/// The schema version of an existing file, read through a read-only connection (nothing is
/// created or written): 0 when it holds no store; throws StoreError when SQLite cannot read it.
int stored_schema_version(const std::string& file);

}  // namespace shelter
