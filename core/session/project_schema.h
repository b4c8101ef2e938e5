// The project file's schema and its migrations (docs/project-format.md).
#pragma once

#include "core/session/sqlite_db.h"
#include "core/util/expected.h"

namespace chiro::session {

// 'CHIR': marks a SQLite file as a ChiroTrack project (PRAGMA application_id).
inline constexpr int kApplicationId = 0x43484952;

// Creates the current schema in an empty database.
util::Status CreateSchema(Database& db);
// The file's schema version; an error for a file that is not a ChiroTrack
// project or was written by a newer ChiroTrack.
util::Expected<int> CheckSchema(Database& db);
// Upgrades an older file in place, one migration per version, each in its own transaction.
util::Status Migrate(Database& db, int from_version);

}  // namespace chiro::session
