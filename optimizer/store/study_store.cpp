#include "store/study_store.h"

#include <algorithm>
#include <chrono>

#include "store/lease_owner.h"
#include "store/series_blob.h"
#include "store/store_schema.h"

namespace shelter {

using nlohmann::json;

namespace {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

StudyRecord read_study(const SqliteStmt& q) {
  StudyRecord s;
  s.id = q.integer(0);
  s.name = q.text(1);
  s.kind = q.text(2);
  s.spec_hash = q.text(3);
  s.spec = json::parse(q.text(4));
  s.parameters = json::parse(q.text(5)).get<std::vector<std::string>>();
  s.record = json::parse(q.text(6)).get<std::vector<std::string>>();
  s.created_at = q.real(7);
  if (!q.is_null(8)) s.status = study_state_named(q.text(8));
  s.status_text = q.text(9);
  if (!q.is_null(10)) s.result = json::parse(q.text(10));
  return s;
}

TrialRecord read_trial(const SqliteStmt& q) {
  TrialRecord t;
  t.id = q.integer(0);
  t.number = static_cast<int>(q.integer(1));
  t.params = json::parse(q.text(2));
  t.scene_hash = q.text(3);
  t.fidelity_dp = q.real(4);
  t.status = stored_trial_state(q.text(5));
  t.reason = q.text(6);
  t.cache_hit = q.integer(7) != 0;
  t.attempts = static_cast<int>(q.integer(8));
  t.wall_s = q.real(9);
  t.phase = q.text(12);
  t.objective = q.real(13);
  t.feasible = q.integer(14) != 0;
  return t;
}

constexpr const char* kTrialColumns =
    "SELECT id, number, params_json, scene_hash, fidelity_dp, status, reason, cache_hit, "
    "attempts, wall_s, study_id, summary_json, phase, objective, feasible FROM trials ";

constexpr const char* kStudyColumns =
    "SELECT id, name, kind, spec_hash, spec_json, parameters_json, record_json, created_at, "
    "status, status_text, result_json "
    "FROM studies ";

}  // namespace

TrialState stored_trial_state(const std::string& text) {
  if (const auto s = trial_state_named(text)) return *s;
  throw StoreError("a trial's stored status \"" + text + "\" is not a trial state");
}

StudyStore::StudyStore(const std::string& file) : db_(file) {
  migrate_store(db_);
}

std::int64_t StudyStore::open_study(const ResolvedStudy& study, bool& created) {
  SqliteTransaction tx(db_);
  SqliteStmt find(db_, "SELECT id FROM studies WHERE spec_hash = ?");
  find.bind(1, study.spec_hash);
  if (find.step()) {
    created = false;
    return find.integer(0);
  }
  json parameters = json::array();
  if (!study.spec.variants.empty()) parameters.push_back("variant");
  for (const auto& v : study.spec.variants)  // label names in the order they first appear
    for (const auto& [key, value] : v.labels.items())
      if (std::find(parameters.begin(), parameters.end(), key) == parameters.end())
        parameters.push_back(key);
  for (const auto& axis : study.spec.grid) parameters.push_back(axis.pointer);
  const double now = unix_now();
  SqliteStmt ins(db_,
                 "INSERT INTO studies (name, kind, spec_json, spec_hash, parameters_json, "
                 "record_json, created_at) VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING id");
  ins.bind(1, study.spec.name).bind(2, study.spec.kind).bind(3, study.spec.source.dump());
  ins.bind(4, study.spec_hash).bind(5, parameters.dump()).bind(6, json(study.spec.record).dump());
  ins.bind(7, now);
  ins.step();
  const std::int64_t id = ins.integer(0);
  ins.reset();
  SqliteStmt trial(db_,
                   "INSERT INTO trials (study_id, number, params_json, scene_json, scene_hash, "
                   "fidelity_dp, status, queued_at) VALUES (?, ?, ?, ?, ?, ?, 'queued', ?)");
  for (const auto& p : study.points) {
    trial.bind(1, id).bind(2, static_cast<std::int64_t>(p.number)).bind(3, p.params.dump());
    trial.bind(4, p.scene.dump()).bind(5, p.scene_hash).bind(6, p.fidelity_dp).bind(7, now);
    trial.run();
    trial.reset();
  }
  tx.commit();
  created = true;
  return id;
}

int StudyStore::requeue_stale(std::int64_t study_id, double now) {
  SqliteTransaction tx(db_);
  std::vector<std::int64_t> stale;
  {
    SqliteStmt q(db_,
                 "SELECT id, owner, lease_until FROM trials WHERE study_id = ? AND "
                 "status = 'running'");
    q.bind(1, study_id);
    while (q.step())
      if (!(q.real(2) >= now) || !lease_owner_alive(q.text(1))) stale.push_back(q.integer(0));
  }
  SqliteStmt up(db_,
                "UPDATE trials SET status = 'queued', owner = NULL, lease_until = NULL, "
                "reason = 'lease expired; re-queued' WHERE id = ? AND status = 'running'");
  for (auto id : stale) {
    up.bind(1, id).run();
    up.reset();
  }
  SqliteStmt cancelled(db_,
                       "UPDATE trials SET status = 'queued', reason = NULL, finished_at = NULL "
                       "WHERE study_id = ? AND status = 'cancelled'");
  cancelled.bind(1, study_id).run();
  const int n = static_cast<int>(stale.size()) + db_.changes();
  tx.commit();
  return n;
}

std::optional<ClaimedTrial> StudyStore::claim(std::int64_t study_id, const std::string& owner,
                                              double now, double lease_s) {
  SqliteStmt q(db_,
               "UPDATE trials SET status = 'running', owner = ?1, started_at = ?2, "
               "heartbeat_at = ?2, lease_until = ?2 + ?3, attempts = attempts + 1, reason = NULL, "
               "finished_at = NULL WHERE id = (SELECT t.id FROM trials t WHERE t.study_id = ?4 AND "
               "t.status = "
               "'queued' AND NOT EXISTS (SELECT 1 FROM trials r WHERE r.scene_hash = "
               "t.scene_hash AND r.status = 'running') ORDER BY t.number LIMIT 1) "
               "RETURNING id, number, params_json, scene_json, scene_hash");
  q.bind(1, owner).bind(2, now).bind(3, lease_s).bind(4, study_id);
  if (!q.step()) return std::nullopt;
  ClaimedTrial t;
  t.id = q.integer(0);
  t.number = static_cast<int>(q.integer(1));
  t.params = json::parse(q.text(2));
  t.scene = json::parse(q.text(3));
  t.scene_hash = q.text(4);
  q.run();
  t.cached = complete_from_cache(t, owner, now);
  return t;
}

bool StudyStore::has_complete(const std::string& scene_hash) {
  SqliteStmt q(db_, "SELECT 1 FROM trials WHERE scene_hash = ? AND status = 'complete' LIMIT 1");
  q.bind(1, scene_hash);
  return q.step();
}

bool StudyStore::complete_from_cache(const ClaimedTrial& t, const std::string& owner, double now) {
  SqliteTransaction tx(db_);
  SqliteStmt find(db_,
                  "SELECT id FROM trials WHERE scene_hash = ? AND status = 'complete' AND id <> ? "
                  "ORDER BY finished_at LIMIT 1");
  find.bind(1, t.scene_hash).bind(2, t.id);
  if (!find.step()) return false;
  const std::int64_t src = find.integer(0);
  SqliteStmt up(db_,
                "UPDATE trials SET status = 'complete', cache_hit = 1, cached_from = ?1, "
                "wall_s = 0, finished_at = ?2, lease_until = NULL, summary_json = (SELECT "
                "summary_json FROM trials WHERE id = ?1) WHERE id = ?3 AND owner = ?4");
  up.bind(1, src).bind(2, now).bind(3, t.id).bind(4, owner).run();
  SqliteStmt m(db_, "INSERT INTO metrics SELECT ?1, name, value FROM metrics WHERE trial_id = ?2");
  m.bind(1, t.id).bind(2, src).run();
  SqliteStmt s(db_,
               "INSERT INTO series SELECT ?1, columns_json, row_count, data FROM series "
               "WHERE trial_id = ?2");
  s.bind(1, t.id).bind(2, src).run();
  tx.commit();
  return true;
}

void StudyStore::heartbeat(std::int64_t study_id, const std::string& owner, double now,
                           double lease_s) {
  SqliteStmt q(db_,
               "UPDATE trials SET heartbeat_at = ?1, lease_until = ?1 + ?2 "
               "WHERE study_id = ?4 AND owner = ?3 AND status = 'running'");
  q.bind(1, now).bind(2, lease_s).bind(3, owner).bind(4, study_id).run();
}

bool StudyStore::finish(std::int64_t trial_id, const std::string& owner,
                        const TrialOutcome& outcome, double now) {
  SqliteTransaction tx(db_);
  SqliteStmt up(db_,
                "UPDATE trials SET status = ?1, reason = ?2, wall_s = ?3, finished_at = ?4, "
                "lease_until = NULL, summary_json = ?5 "
                "WHERE id = ?6 AND owner = ?7 AND status = 'running'");
  up.bind(1, state_name(outcome.status)).bind(3, outcome.wall_s).bind(4, now).bind(6, trial_id).bind(7, owner);
  if (outcome.reason.empty())
    up.bind_null(2);
  else
    up.bind(2, outcome.reason);
  if (outcome.summary_json.empty())
    up.bind_null(5);
  else
    up.bind(5, outcome.summary_json);
  up.run();
  if (db_.changes() != 1) {  // lease lost: the trial was requeued; keep its new owner's result
    SqliteStmt lost(db_, "UPDATE trials SET lease_lost = lease_lost + 1 WHERE id = ?");
    lost.bind(1, trial_id).run();
    tx.commit();
    return false;
  }
  SqliteStmt m(db_, "INSERT INTO metrics (trial_id, name, value) VALUES (?, ?, ?)");
  for (const auto& [name, value] : outcome.metrics) {
    m.bind(1, trial_id).bind(2, name).bind(3, value).run();
    m.reset();
  }
  if (!outcome.series_names.empty()) {
    SqliteStmt s(
        db_, "INSERT INTO series (trial_id, columns_json, row_count, data) VALUES (?, ?, ?, ?)");
    s.bind(1, trial_id).bind(2, json(outcome.series_names).dump());
    s.bind(3, static_cast<std::int64_t>(outcome.series.size()));
    s.bind_blob(4, encode_series(outcome.series, outcome.series_names.size())).run();
  }
  tx.commit();
  return true;
}

void StudyStore::release(std::int64_t trial_id, const std::string& owner, TrialState status,
                         const std::string& reason) {
  SqliteStmt q(db_,
               "UPDATE trials SET status = ?1, reason = ?2, owner = NULL, lease_until = NULL, "
               "finished_at = CASE WHEN ?1 = 'cancelled' THEN ?5 ELSE finished_at END "
               "WHERE id = ?3 AND owner = ?4 AND status = 'running'");
  q.bind(1, state_name(status)).bind(2, reason).bind(3, trial_id).bind(4, owner).bind(5, unix_now()).run();
}

int StudyStore::release_all(std::int64_t study_id, const std::string& owner,
                            const std::string& reason) {
  SqliteStmt q(db_,
               "UPDATE trials SET status = 'queued', reason = ?1, owner = NULL, lease_until = NULL "
               "WHERE study_id = ?2 AND owner = ?3 AND status = 'running'");
  q.bind(1, reason).bind(2, study_id).bind(3, owner).run();
  return db_.changes();
}

void StudyStore::set_study_status(std::int64_t study_id, StudyState status,
                                  const std::string& text) {
  SqliteStmt q(db_, "UPDATE studies SET status = ?, status_text = ? WHERE id = ?");
  q.bind(1, state_name(status)).bind(2, text).bind(3, study_id).run();
}

int StudyStore::cancel_queued(std::int64_t study_id, const std::string& reason) {
  SqliteStmt q(db_,
               "UPDATE trials SET status = 'cancelled', reason = ?, finished_at = ? "
               "WHERE study_id = ? AND status = 'queued'");
  q.bind(1, reason).bind(2, unix_now()).bind(3, study_id).run();
  return db_.changes();
}

TrialCounts StudyStore::counts(std::int64_t study_id) {
  TrialCounts c;
  SqliteStmt q(db_,
               "SELECT status, count(*), sum(cache_hit) FROM trials WHERE study_id = ? "
               "GROUP BY status");
  q.bind(1, study_id);
  while (q.step()) {
    const int n = static_cast<int>(q.integer(1));
    c.total += n;
    c.cache_hits += static_cast<int>(q.integer(2));
    switch (stored_trial_state(q.text(0))) {
      case TrialState::Queued: c.queued = n; break;
      case TrialState::Running: c.running = n; break;
      case TrialState::Complete: c.complete = n; break;
      case TrialState::Unstable: c.unstable = n; break;
      case TrialState::Failed: c.failed = n; break;
      case TrialState::Cancelled: c.cancelled = n; break;
      case TrialState::Pruned: c.pruned = n; break;
    }
  }
  return c;
}

TrialTimes StudyStore::trial_times(std::int64_t study_id) {
  TrialTimes t;
  SqliteStmt q(db_, "SELECT min(started_at), max(finished_at) FROM trials WHERE study_id = ?");
  q.bind(1, study_id);
  if (!q.step()) return t;
  if (!q.is_null(0)) t.first_started_at = q.real(0);
  if (!q.is_null(1)) t.last_finished_at = q.real(1);
  return t;
}

std::vector<StudyRecord> StudyStore::studies() {
  std::vector<StudyRecord> out;
  SqliteStmt q(db_, std::string(kStudyColumns) + "ORDER BY id");
  while (q.step()) out.push_back(read_study(q));
  return out;
}

std::optional<StudyRecord> StudyStore::study(std::int64_t id) {
  SqliteStmt q(db_, std::string(kStudyColumns) + "WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_study(q);
}

std::vector<TrialRecord> StudyStore::trials(std::int64_t study_id, bool with_series) {
  std::vector<TrialRecord> out;
  std::map<std::int64_t, std::size_t> index;
  SqliteStmt q(db_, std::string(kTrialColumns) + "WHERE study_id = ? ORDER BY number");
  q.bind(1, study_id);
  while (q.step()) {
    TrialRecord t = read_trial(q);
    index[t.id] = out.size();
    out.push_back(std::move(t));
  }
  SqliteStmt m(db_,
               "SELECT m.trial_id, m.name, m.value FROM metrics m JOIN trials t ON t.id = "
               "m.trial_id WHERE t.study_id = ?");
  m.bind(1, study_id);
  while (m.step()) out[index.at(m.integer(0))].metrics[m.text(1)] = m.real(2);
  if (!with_series) return out;
  SqliteStmt s(db_,
               "SELECT s.trial_id, s.columns_json, s.data FROM series s JOIN trials t ON t.id = "
               "s.trial_id WHERE t.study_id = ?");
  s.bind(1, study_id);
  while (s.step()) {
    TrialRecord& t = out[index.at(s.integer(0))];
    t.series_names = json::parse(s.text(1)).get<std::vector<std::string>>();
    t.series = decode_series(s.blob(2), t.series_names.size());
  }
  return out;
}

std::optional<TrialDetail> StudyStore::trial(std::int64_t trial_id) {
  SqliteStmt q(db_, std::string(kTrialColumns) + "WHERE id = ?");
  q.bind(1, trial_id);
  if (!q.step()) return std::nullopt;
  TrialDetail d;
  d.trial = read_trial(q);
  d.study_id = q.integer(10);
  d.summary_json = q.text(11);
  SqliteStmt sc(db_, "SELECT scene_json FROM trials WHERE id = ?");
  sc.bind(1, trial_id);
  if (sc.step()) d.scene = json::parse(sc.text(0), nullptr, false);
  SqliteStmt m(db_, "SELECT name, value FROM metrics WHERE trial_id = ?");
  m.bind(1, trial_id);
  while (m.step()) d.trial.metrics[m.text(0)] = m.real(1);
  SqliteStmt s(db_, "SELECT columns_json, data FROM series WHERE trial_id = ?");
  s.bind(1, trial_id);
  if (s.step()) {
    d.trial.series_names = json::parse(s.text(0)).get<std::vector<std::string>>();
    d.trial.series = decode_series(s.blob(1), d.trial.series_names.size());
  }
  return d;
}

std::map<std::int64_t, json> StudyStore::trial_scenes(std::int64_t study_id) {
  std::map<std::int64_t, json> out;
  SqliteStmt q(db_, "SELECT id, scene_json FROM trials WHERE study_id = ?");
  q.bind(1, study_id);
  while (q.step()) out[q.integer(0)] = json::parse(q.text(1));
  return out;
}

}  // namespace shelter
