#include "store/search_trials.h"

#include <chrono>

namespace shelter {

using nlohmann::json;

namespace {

std::map<std::string, double> read_metrics(SqliteDb& db, std::int64_t trial_id) {
  std::map<std::string, double> out;
  SqliteStmt q(db, "SELECT name, value FROM metrics WHERE trial_id = ?");
  q.bind(1, trial_id);
  while (q.step()) out[q.text(0)] = q.real(1);
  return out;
}

constexpr const char* kTrialColumns =
    "SELECT id, scene_hash, status, reason, fidelity_dp, wall_s, cache_hit, owner FROM trials ";

StoredTrial read_trial(SqliteDb& db, const SqliteStmt& q) {
  StoredTrial t;
  t.id = q.integer(0);
  t.scene_hash = q.text(1);
  t.status = stored_trial_state(q.text(2));
  t.reason = q.text(3);
  t.fidelity_dp = q.real(4);
  t.wall_s = q.real(5);
  t.cache_hit = q.integer(6) != 0;
  t.owner = q.text(7);
  t.metrics = read_metrics(db, t.id);
  return t;
}

}  // namespace

std::int64_t SearchTrials::open_study(const std::string& name, const json& spec,
                                       const std::string& spec_hash,
                                       const std::vector<std::string>& parameters,
                                       const std::vector<std::string>& record, bool& created) {
  SqliteDb& db = store_.db();
  SqliteTransaction tx(db);
  SqliteStmt find(db, "SELECT id FROM studies WHERE spec_hash = ?");
  find.bind(1, spec_hash);
  if (find.step()) {
    created = false;
    const std::int64_t id = find.integer(0);
    find.reset();
    SqliteStmt up(db, "UPDATE studies SET status = 'running' WHERE id = ?");
    up.bind(1, id).run();
    tx.commit();
    return id;
  }
  SqliteStmt ins(
      db,
      "INSERT INTO studies (name, kind, spec_json, spec_hash, parameters_json, "
      "record_json, created_at, status) VALUES (?, 'optimize', ?, ?, ?, ?, ?, 'running') "
      "RETURNING id");
  ins.bind(1, name).bind(2, spec.dump()).bind(3, spec_hash).bind(4, json(parameters).dump());
  ins.bind(5, json(record).dump());
  ins.bind(
      6,
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
  ins.step();
  const std::int64_t id = ins.integer(0);
  ins.reset();
  tx.commit();
  created = true;
  return id;
}

std::optional<StoredTrial> SearchTrials::trial(std::int64_t study_id, int number) {
  SqliteStmt q(store_.db(), std::string(kTrialColumns) + "WHERE study_id = ? AND number = ?");
  q.bind(1, study_id).bind(2, static_cast<std::int64_t>(number));
  if (!q.step()) return std::nullopt;
  return read_trial(store_.db(), q);
}

void SearchTrials::remove_trial(std::int64_t trial_id) {
  SqliteStmt q(store_.db(), "DELETE FROM trials WHERE id = ?");
  q.bind(1, trial_id).run();
}

std::int64_t SearchTrials::start_trial(std::int64_t study_id, const NewTrial& t,
                                        const std::string& owner, double now, double lease_s) {
  SqliteStmt q(store_.db(),
               "INSERT INTO trials (study_id, number, params_json, scene_json, scene_hash, "
               "fidelity_dp, status, queued_at, started_at, heartbeat_at, lease_until, owner, "
               "attempts, phase, run_index) VALUES (?1, ?2, ?3, ?4, ?5, ?6, 'running', ?7, ?7, "
               "?7, ?7 + ?11, ?8, 1, ?9, ?10) RETURNING id");
  q.bind(1, study_id).bind(2, static_cast<std::int64_t>(t.number)).bind(3, t.params.dump());
  q.bind(4, t.scene.dump()).bind(5, t.scene_hash).bind(6, t.fidelity_dp).bind(7, now);
  q.bind(8, owner).bind(9, t.phase).bind(10, static_cast<std::int64_t>(t.run)).bind(11, lease_s);
  q.step();
  const std::int64_t id = q.integer(0);
  q.reset();
  return id;
}

bool SearchTrials::restart_trial(std::int64_t trial_id, const std::string& owner, double now,
                                  double lease_s) {
  SqliteStmt q(store_.db(),
               "UPDATE trials SET status = 'running', owner = ?1, started_at = ?2, "
               "heartbeat_at = ?2, lease_until = ?2 + ?3, attempts = attempts + 1, reason = NULL, "
               "finished_at = NULL WHERE id = ?4 AND status IN ('queued', 'cancelled')");
  q.bind(1, owner).bind(2, now).bind(3, lease_s).bind(4, trial_id).run();
  return store_.db().changes() == 1;
}

std::optional<StoredTrial> SearchTrials::reusable(const std::string& scene_hash,
                                                   std::int64_t except,
                                                   std::optional<double> prune_above) {
  SqliteStmt q(store_.db(),
               std::string(kTrialColumns) +
                   "WHERE scene_hash = ? AND id <> ? AND status IN ('complete', 'unstable') "
                   "ORDER BY id LIMIT 1");
  q.bind(1, scene_hash).bind(2, except);
  if (q.step()) return read_trial(store_.db(), q);
  if (!prune_above) return std::nullopt;
  // A design pruned before stands again while its running max is still above the threshold.
  SqliteStmt p(store_.db(),
               std::string(kTrialColumns) +
                   "WHERE scene_hash = ? AND id <> ? AND status = 'pruned' AND objective > ? "
                   "ORDER BY id LIMIT 1");
  p.bind(1, scene_hash).bind(2, except).bind(3, *prune_above);
  if (p.step()) return read_trial(store_.db(), p);
  return std::nullopt;
}

bool SearchTrials::copy_result(std::int64_t trial_id, std::int64_t source_id,
                                const std::string& owner, double now) {
  SqliteDb& db = store_.db();
  SqliteTransaction tx(db);
  SqliteStmt up(db,
                "UPDATE trials SET (status, reason, summary_json) = (SELECT status, reason, "
                "summary_json FROM trials WHERE id = ?1), cache_hit = 1, cached_from = ?1, "
                "wall_s = 0, finished_at = ?2, lease_until = NULL "
                "WHERE id = ?3 AND owner = ?4 AND status = 'running'");
  up.bind(1, source_id).bind(2, now).bind(3, trial_id).bind(4, owner).run();
  if (db.changes() != 1) return false;
  SqliteStmt m(db, "INSERT INTO metrics SELECT ?1, name, value FROM metrics WHERE trial_id = ?2");
  m.bind(1, trial_id).bind(2, source_id).run();
  SqliteStmt s(db,
               "INSERT INTO series SELECT ?1, columns_json, row_count, data FROM series "
               "WHERE trial_id = ?2");
  s.bind(1, trial_id).bind(2, source_id).run();
  tx.commit();
  return true;
}

void SearchTrials::judge(std::int64_t trial_id, double objective, bool feasible) {
  SqliteStmt q(store_.db(), "UPDATE trials SET objective = ?, feasible = ? WHERE id = ?");
  q.bind(1, objective).bind(2, static_cast<std::int64_t>(feasible ? 1 : 0)).bind(3, trial_id);
  q.run();
}

void SearchTrials::set_status(std::int64_t study_id, StudyState status,
                               const std::string& text, const json& result) {
  SqliteStmt q(store_.db(),
               "UPDATE studies SET status = ?, status_text = ?, result_json = ? WHERE id = ?");
  q.bind(1, state_name(status)).bind(2, text).bind(3, result.dump()).bind(4, study_id).run();
}

}  // namespace shelter
