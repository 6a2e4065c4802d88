#pragma once
/// Fixtures of the store tests: a fresh SQLite file name and a sweep study of N real (tiny,
/// parsed) hydrostatic scenes that differ in one field, stored without running anything.
#include <filesystem>
#include <string>

#include "study/study_resolution.h"

namespace shelter::test {

/// A store file under the temp dir, unique to this process; any old copy (and its WAL) removed.
std::filesystem::path fresh_db(const std::string& name);

/// A resolved sweep of `points` hydrostatic scenes (artificial viscosity 0.01, 0.02, ...),
/// with spec hash `spec_hash`.
ResolvedStudy synthetic_study(int points, const std::string& spec_hash = "spec-hash");

}  // namespace shelter::test
