#pragma once
/// The store's schema as an ordered list of migrations, tracked by PRAGMA user_version.
#include <string>

#include "store/sqlite_db.h"

namespace shelter {

/// Schema version this program writes.
int store_schema_version();

/// Brings the database to `target` (store_schema_version() when negative; tests name an older
/// one to build a store as an older program left it), one migration per transaction, with
/// foreign keys checked after each; throws StoreError when the file is newer than this program.
void migrate_store(SqliteDb& db, int target = -1);

/// The schema version of an existing file, read through a read-only connection (nothing is
/// created or written): 0 when it holds no store; throws StoreError when SQLite cannot read it.
int stored_schema_version(const std::string& file);

}  // namespace shelter
