#include "shepherd/service/job_store.h"

#include <sqlite3.h>

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "google/protobuf/text_format.h"
#include "src/wal_checkpointer.h"
#include "src/wal_frames.h"

namespace shepherd::service {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS jobs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  name TEXT NOT NULL,
  state TEXT NOT NULL,
  spec BLOB NOT NULL,
  spec_text TEXT NOT NULL,
  budget INTEGER NOT NULL,
  budget_used INTEGER NOT NULL DEFAULT 0,
  results INTEGER NOT NULL DEFAULT 0,
  iteration INTEGER NOT NULL DEFAULT 0,
  best_candidate INTEGER,
  best_controller TEXT,
  best_cost REAL,
  best_evaluations INTEGER,
  error TEXT NOT NULL DEFAULT '',
  created_unix_ms INTEGER NOT NULL,
  finished_unix_ms INTEGER NOT NULL DEFAULT 0,
  owner TEXT NOT NULL DEFAULT ''
);
CREATE TABLE IF NOT EXISTS candidates (
  job_id INTEGER NOT NULL,
  candidate INTEGER NOT NULL,
  controller TEXT NOT NULL,
  PRIMARY KEY (job_id, candidate)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS evaluations (
  job_id INTEGER NOT NULL,
  evaluation_id INTEGER NOT NULL,
  candidate INTEGER NOT NULL,
  instance_index INTEGER NOT NULL,
  instance TEXT NOT NULL,
  seed INTEGER NOT NULL,
  cost REAL NOT NULL,
  score REAL NOT NULL,
  worker TEXT NOT NULL,
  wall_seconds REAL NOT NULL,
  finished_unix_ms INTEGER NOT NULL,
  PRIMARY KEY (job_id, evaluation_id)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS meta (
  key TEXT PRIMARY KEY,
  value INTEGER NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS settings (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS checkpoints (
  job_id INTEGER PRIMARY KEY,
  engine_state BLOB NOT NULL,
  results INTEGER NOT NULL,
  saved_unix_ms INTEGER NOT NULL
);
)sql";

// Seeds are unsigned 64-bit; SQLite integers are signed: stored as the same bits.
sqlite3_int64 ToSql(std::uint64_t v) { return static_cast<sqlite3_int64>(v); }
std::uint64_t FromSql(sqlite3_int64 v) { return static_cast<std::uint64_t>(v); }

std::string Text(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? std::string(reinterpret_cast<const char*>(t), sqlite3_column_bytes(s, col))
           : std::string();
}

const char* StateName(proto::JobState s) {
  switch (s) {
    case proto::JOB_QUEUED: return "queued";
    case proto::JOB_RUNNING: return "running";
    case proto::JOB_DONE: return "done";
    case proto::JOB_FAILED: return "failed";
    case proto::JOB_CANCELLED: return "cancelled";
    default: return "unspecified";
  }
}

proto::JobState StateFromName(const std::string& s) {
  if (s == "queued") return proto::JOB_QUEUED;
  if (s == "running") return proto::JOB_RUNNING;
  if (s == "done") return proto::JOB_DONE;
  if (s == "failed") return proto::JOB_FAILED;
  if (s == "cancelled") return proto::JOB_CANCELLED;
  return proto::JOB_STATE_UNSPECIFIED;
}

// Finalizes a statement when it goes out of scope.
struct Stmt {
  sqlite3_stmt* s = nullptr;
  ~Stmt() { sqlite3_finalize(s); }
};

constexpr const char* kJobColumns =
    "id, name, state, spec, budget, budget_used, results, iteration, best_candidate, "
    "best_controller, best_cost, best_evaluations, error, created_unix_ms, finished_unix_ms, "
    "owner";

proto::JobStatus JobFromRow(sqlite3_stmt* s) {
  proto::JobStatus j;
  j.set_job_id(FromSql(sqlite3_column_int64(s, 0)));
  j.set_name(Text(s, 1));
  j.set_state(StateFromName(Text(s, 2)));
  j.mutable_spec()->ParseFromArray(sqlite3_column_blob(s, 3), sqlite3_column_bytes(s, 3));
  j.set_budget(sqlite3_column_int64(s, 4));
  j.set_budget_used(sqlite3_column_int64(s, 5));
  j.set_results(sqlite3_column_int64(s, 6));
  j.set_iteration(sqlite3_column_int(s, 7));
  if (sqlite3_column_type(s, 8) != SQLITE_NULL) {
    proto::DesignInfo* best = j.mutable_best();
    best->set_candidate(FromSql(sqlite3_column_int64(s, 8)));
    best->set_controller(Text(s, 9));
    best->set_estimated_cost(sqlite3_column_double(s, 10));
    best->set_evaluations(sqlite3_column_int(s, 11));
  }
  j.set_error(Text(s, 12));
  j.set_created_unix_ms(sqlite3_column_int64(s, 13));
  j.set_finished_unix_ms(sqlite3_column_int64(s, 14));
  j.set_owner(Text(s, 15));
  return j;
}

// One evaluation row: job_id, evaluation_id, candidate, instance_index, instance, seed,
// controller, cost, score, worker, wall_seconds, finished_unix_ms.
EvaluationRecord EvaluationFromRow(sqlite3_stmt* s) {
  EvaluationRecord r;
  r.job_id = FromSql(sqlite3_column_int64(s, 0));
  r.evaluation_id = FromSql(sqlite3_column_int64(s, 1));
  r.candidate = FromSql(sqlite3_column_int64(s, 2));
  r.instance_index = sqlite3_column_int(s, 3);
  r.instance = Text(s, 4);
  r.seed = FromSql(sqlite3_column_int64(s, 5));
  r.controller = Text(s, 6);
  r.cost = sqlite3_column_double(s, 7);
  r.score = sqlite3_column_double(s, 8);
  r.worker = Text(s, 9);
  r.wall_seconds = sqlite3_column_double(s, 10);
  r.finished_unix_ms = sqlite3_column_int64(s, 11);
  return r;
}

// Evaluation rows a multi-row INSERT carries: SQLite's cost of a statement (start, halt,
// reset) is then paid once for many rows, about a fifth of a one-row INSERT's instructions.
constexpr int kRowsPerInsert = 16;
constexpr int kEvaluationColumns = 11;

std::string InsertEvaluationsSql(int rows) {
  std::string sql =
      "INSERT OR IGNORE INTO evaluations (job_id, evaluation_id, candidate, instance_index, "
      "instance, seed, cost, score, worker, wall_seconds, finished_unix_ms) VALUES ";
  for (int r = 0; r < rows; ++r) sql += r == 0 ? "(?,?,?,?,?,?,?,?,?,?,?)" : ",(?,?,?,?,?,?,?,?,?,?,?)";
  return sql;
}

// Binds `r` as the row whose first parameter is `first` (1-based) of an InsertEvaluationsSql
// statement. The texts are bound without a copy: they must outlive the statement's step.
void BindEvaluation(sqlite3_stmt* e, int first, const EvaluationRecord& r) {
  sqlite3_bind_int64(e, first, ToSql(r.job_id));
  sqlite3_bind_int64(e, first + 1, ToSql(r.evaluation_id));
  sqlite3_bind_int64(e, first + 2, ToSql(r.candidate));
  sqlite3_bind_int(e, first + 3, r.instance_index);
  sqlite3_bind_text(e, first + 4, r.instance.data(), static_cast<int>(r.instance.size()),
                    SQLITE_STATIC);
  sqlite3_bind_int64(e, first + 5, ToSql(r.seed));
  sqlite3_bind_double(e, first + 6, r.cost);
  sqlite3_bind_double(e, first + 7, r.score);
  sqlite3_bind_text(e, first + 8, r.worker.data(), static_cast<int>(r.worker.size()),
                    SQLITE_STATIC);
  sqlite3_bind_double(e, first + 9, r.wall_seconds);
  sqlite3_bind_int64(e, first + 10, r.finished_unix_ms);
}

}  // namespace

absl::StatusOr<std::unique_ptr<JobStore>> JobStore::Open(const std::string& path) {
  const std::int64_t wal_frames_on_disk = CommittedWalFrames(path + "-wal");
  sqlite3* db = nullptr;
  // NOMUTEX: one thread owns the connection (see the header), so SQLite's per-call mutexes
  // are pure cost (a few % of a result's journaling).
  if (sqlite3_open_v2(path.c_str(), &db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return absl::UnavailableError(absl::StrCat("cannot open job store ", path, ": ", msg));
  }
  std::unique_ptr<JobStore> store(new JobStore(db));
  sqlite3_busy_timeout(db, 5000);
  for (const char* pragma : {"PRAGMA journal_mode=WAL;", "PRAGMA synchronous=NORMAL;",
                             "PRAGMA foreign_keys=OFF;"}) {
    if (absl::Status st = store->Exec(pragma); !st.ok()) return st;
  }
  if (wal_frames_on_disk > 0) {
    // The frames SQLite recovered (its wal-index is rebuilt by the first connection).
    auto p = store->Prepare("PRAGMA wal_checkpoint(PASSIVE)");
    if (!p.ok()) return p.status();
    Stmt s{*p};
    if (sqlite3_step(s.s) == SQLITE_ROW && sqlite3_column_int(s.s, 0) == 0) {
      store->wal_frames_dropped_ =
          std::max<std::int64_t>(0, wal_frames_on_disk - sqlite3_column_int64(s.s, 1));
    }
  }
  if (absl::Status st = store->Exec(kSchema); !st.ok()) return st;
  if (absl::Status st = store->AddOwnerColumn(); !st.ok()) return st;
  auto ins = store->Prepare(InsertEvaluationsSql(1).c_str());
  if (!ins.ok()) return ins.status();
  store->insert_evaluation_ = *ins;
  auto many = store->Prepare(InsertEvaluationsSql(kRowsPerInsert).c_str());
  if (!many.ok()) return many.status();
  store->insert_evaluations_ = *many;
  auto cand = store->Prepare(
      "INSERT OR IGNORE INTO candidates (job_id, candidate, controller) VALUES (?,?,?)");
  if (!cand.ok()) return cand.status();
  store->insert_candidate_ = *cand;
  auto begin = store->Prepare("BEGIN IMMEDIATE");
  if (!begin.ok()) return begin.status();
  store->begin_ = *begin;
  auto commit = store->Prepare("COMMIT");
  if (!commit.ok()) return commit.status();
  store->commit_ = *commit;
  store->checkpointer_ = WalCheckpointer::Start(path, db);
  return store;
}

JobStore::JobStore(sqlite3* db) : db_(db) {}

JobStore::~JobStore() {
  checkpointer_.reset();  // before the last connection closes (it merges the log)
  sqlite3_finalize(insert_evaluation_);
  sqlite3_finalize(insert_evaluations_);
  sqlite3_finalize(insert_candidate_);
  sqlite3_finalize(begin_);
  sqlite3_finalize(commit_);
  sqlite3_close(db_);
}

absl::Status JobStore::Error(absl::string_view what) const {
  return absl::InternalError(absl::StrCat("job store: ", what, ": ", sqlite3_errmsg(db_)));
}

absl::Status JobStore::Exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    return absl::InternalError(absl::StrCat("job store: ", msg));
  }
  return absl::OkStatus();
}

absl::Status JobStore::Step(sqlite3_stmt* statement, absl::string_view what) {
  const int rc = sqlite3_step(statement);
  absl::Status st = rc == SQLITE_DONE ? absl::OkStatus() : Error(what);
  sqlite3_reset(statement);
  return st;
}

absl::StatusOr<sqlite3_stmt*> JobStore::Prepare(const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK) return Error(sql);
  return s;
}

// A store written before jobs had an owner gets the column (its jobs belong to nobody).
absl::Status JobStore::AddOwnerColumn() {
  auto p = Prepare("SELECT 1 FROM pragma_table_info('jobs') WHERE name='owner'");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  const int rc = sqlite3_step(s.s);
  if (rc == SQLITE_ROW) return absl::OkStatus();
  if (rc != SQLITE_DONE) return Error("read the jobs table's columns");
  return Exec("ALTER TABLE jobs ADD COLUMN owner TEXT NOT NULL DEFAULT '';");
}

absl::StatusOr<std::uint64_t> JobStore::InsertJob(const proto::JobSpec& spec,
                                                  std::int64_t now_unix_ms,
                                                  const std::string& owner) {
  auto p = Prepare(
      "INSERT INTO jobs (name, state, spec, spec_text, budget, created_unix_ms, owner) "
      "VALUES (?,?,?,?,?,?,?)");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  std::string blob = spec.SerializeAsString();
  std::string text;
  google::protobuf::TextFormat::PrintToString(spec, &text);
  sqlite3_bind_text(s.s, 1, spec.name().c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.s, 2, StateName(proto::JOB_QUEUED), -1, SQLITE_STATIC);
  sqlite3_bind_blob(s.s, 3, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s.s, 4, text.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.s, 5, spec.budget() > 0 ? spec.budget() : spec.engine().budget());
  sqlite3_bind_int64(s.s, 6, now_unix_ms);
  sqlite3_bind_text(s.s, 7, owner.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.s) != SQLITE_DONE) return Error("insert job");
  return FromSql(sqlite3_last_insert_rowid(db_));
}

absl::Status JobStore::UpdateJob(const proto::JobStatus& j) {
  auto p = Prepare(
      "UPDATE jobs SET state=?, budget_used=?, results=?, iteration=?, best_candidate=?, "
      "best_controller=?, best_cost=?, best_evaluations=?, error=?, finished_unix_ms=? "
      "WHERE id=?");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_text(s.s, 1, StateName(j.state()), -1, SQLITE_STATIC);
  sqlite3_bind_int64(s.s, 2, j.budget_used());
  sqlite3_bind_int64(s.s, 3, j.results());
  sqlite3_bind_int(s.s, 4, j.iteration());
  if (j.has_best()) {
    sqlite3_bind_int64(s.s, 5, ToSql(j.best().candidate()));
    sqlite3_bind_text(s.s, 6, j.best().controller().c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_double(s.s, 7, j.best().estimated_cost());
    sqlite3_bind_int(s.s, 8, j.best().evaluations());
  } else {
    for (int c = 5; c <= 8; ++c) sqlite3_bind_null(s.s, c);
  }
  sqlite3_bind_text(s.s, 9, j.error().c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.s, 10, j.finished_unix_ms());
  sqlite3_bind_int64(s.s, 11, ToSql(j.job_id()));
  if (sqlite3_step(s.s) != SQLITE_DONE) return Error("update job");
  if (sqlite3_changes(db_) != 1) {
    return absl::NotFoundError(absl::StrCat("job ", j.job_id(), " does not exist"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<proto::JobStatus>> JobStore::ListJobs(std::uint64_t from,
                                                                std::int64_t limit) {
  std::string sql =
      absl::StrCat("SELECT ", kJobColumns, " FROM jobs WHERE id>=? ORDER BY id LIMIT ?");
  auto p = Prepare(sql.c_str());
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_int64(s.s, 1, ToSql(from));
  sqlite3_bind_int64(s.s, 2, limit);  // SQLite: a negative LIMIT is no limit
  std::vector<proto::JobStatus> jobs;
  int rc;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) jobs.push_back(JobFromRow(s.s));
  if (rc != SQLITE_DONE) return Error("list jobs");
  return jobs;
}

absl::StatusOr<std::int64_t> JobStore::CountJobs() {
  auto p = Prepare("SELECT COUNT(*) FROM jobs");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  if (sqlite3_step(s.s) != SQLITE_ROW) return Error("count jobs");
  return sqlite3_column_int64(s.s, 0);
}

absl::StatusOr<std::int64_t> JobStore::Session() {
  auto p = Prepare("SELECT value FROM meta WHERE key='session'");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  const int rc = sqlite3_step(s.s);
  if (rc == SQLITE_DONE) return 0;
  if (rc != SQLITE_ROW) return Error("read the session");
  return sqlite3_column_int64(s.s, 0);
}

absl::StatusOr<std::int64_t> JobStore::BeginSession() {
  if (absl::Status st = Exec("INSERT INTO meta (key, value) VALUES ('session', 1) "
                             "ON CONFLICT(key) DO UPDATE SET value = value + 1;");
      !st.ok()) {
    return st;
  }
  return Session();
}

absl::StatusOr<std::optional<std::string>> JobStore::LoadSetting(const std::string& key) {
  auto p = Prepare("SELECT value FROM settings WHERE key=?");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_text(s.s, 1, key.data(), static_cast<int>(key.size()), SQLITE_STATIC);
  const int rc = sqlite3_step(s.s);
  if (rc == SQLITE_DONE) return std::optional<std::string>();
  if (rc != SQLITE_ROW) return Error("read a setting");
  return std::optional<std::string>(Text(s.s, 0));
}

absl::Status JobStore::SaveSetting(const std::string& key, const std::optional<std::string>& value) {
  auto p = Prepare(value ? "INSERT OR REPLACE INTO settings (key, value) VALUES (?, ?)"
                         : "DELETE FROM settings WHERE key=?");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_text(s.s, 1, key.data(), static_cast<int>(key.size()), SQLITE_STATIC);
  if (value) sqlite3_bind_text(s.s, 2, value->data(), static_cast<int>(value->size()), SQLITE_STATIC);
  if (sqlite3_step(s.s) != SQLITE_DONE) return Error("write a setting");
  return absl::OkStatus();
}

absl::StatusOr<std::vector<JournalGap>> JobStore::JournalGaps() {
  auto p = Prepare(
      "SELECT j.id, j.state, j.results, "
      "(SELECT COUNT(*) FROM evaluations e WHERE e.job_id = j.id) AS journaled "
      "FROM jobs j WHERE journaled < j.results ORDER BY j.id");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  std::vector<JournalGap> gaps;
  int rc;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) {
    gaps.push_back({FromSql(sqlite3_column_int64(s.s, 0)), StateFromName(Text(s.s, 1)),
                    sqlite3_column_int64(s.s, 2), sqlite3_column_int64(s.s, 3)});
  }
  if (rc != SQLITE_DONE) return Error("compare jobs with their evaluations");
  return gaps;
}

absl::StatusOr<proto::JobStatus> JobStore::GetJob(std::uint64_t job_id) {
  std::string sql = absl::StrCat("SELECT ", kJobColumns, " FROM jobs WHERE id=?");
  auto p = Prepare(sql.c_str());
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_int64(s.s, 1, ToSql(job_id));
  int rc = sqlite3_step(s.s);
  if (rc == SQLITE_ROW) return JobFromRow(s.s);
  if (rc == SQLITE_DONE) return absl::NotFoundError(absl::StrCat("no job ", job_id));
  return Error("get job");
}

absl::Status JobStore::AppendEvaluations(std::span<const EvaluationRecord> records) {
  if (records.empty()) return absl::OkStatus();
  if (absl::Status st = Step(begin_, "begin"); !st.ok()) return st;
  auto fail = [this](absl::string_view what) {
    absl::Status err = Error(what);
    Exec("ROLLBACK").IgnoreError();
    return err;
  };
  for (const EvaluationRecord& r : records) {
    // An empty controller: the candidate's controller was stored with an earlier evaluation.
    if (r.controller.empty()) continue;
    sqlite3_stmt* c = insert_candidate_;
    sqlite3_reset(c);
    sqlite3_bind_int64(c, 1, ToSql(r.job_id));
    sqlite3_bind_int64(c, 2, ToSql(r.candidate));
    sqlite3_bind_text(c, 3, r.controller.data(), static_cast<int>(r.controller.size()),
                      SQLITE_STATIC);
    if (sqlite3_step(c) != SQLITE_DONE) return fail("insert candidate");
  }
  // Rows kRowsPerInsert at a time, the rest one by one (the table's order is its key's).
  std::size_t i = 0;
  for (; records.size() - i >= kRowsPerInsert; i += kRowsPerInsert) {
    sqlite3_stmt* e = insert_evaluations_;
    sqlite3_reset(e);
    for (int k = 0; k < kRowsPerInsert; ++k) BindEvaluation(e, 1 + k * kEvaluationColumns, records[i + k]);
    if (sqlite3_step(e) != SQLITE_DONE) return fail("insert evaluations");
  }
  for (; i < records.size(); ++i) {
    sqlite3_stmt* e = insert_evaluation_;
    sqlite3_reset(e);
    BindEvaluation(e, 1, records[i]);
    if (sqlite3_step(e) != SQLITE_DONE) return fail("insert evaluation");
  }
  sqlite3_reset(insert_candidate_);
  sqlite3_reset(insert_evaluation_);
  sqlite3_reset(insert_evaluations_);
  if (absl::Status st = Step(commit_, "commit"); !st.ok()) {
    Exec("ROLLBACK").IgnoreError();
    return st;
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<EvaluationRecord>> JobStore::LoadEvaluations(std::uint64_t job_id) {
  auto p = Prepare(
      "SELECT e.job_id, e.evaluation_id, e.candidate, e.instance_index, e.instance, e.seed, "
      "c.controller, e.cost, e.score, e.worker, e.wall_seconds, e.finished_unix_ms "
      "FROM evaluations e LEFT JOIN candidates c "
      "ON c.job_id = e.job_id AND c.candidate = e.candidate "
      "WHERE e.job_id=? ORDER BY e.evaluation_id");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_int64(s.s, 1, ToSql(job_id));
  std::vector<EvaluationRecord> out;
  int rc;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) out.push_back(EvaluationFromRow(s.s));
  if (rc != SQLITE_DONE) return Error("load evaluations");
  return out;
}

absl::StatusOr<std::vector<EvaluationRecord>> JobStore::LoadEvaluationsFrom(
    std::uint64_t job_id, std::uint64_t from, std::int64_t limit) {
  // The same columns without the controllers (a page need not carry them): '' in their place.
  auto p = Prepare(
      "SELECT job_id, evaluation_id, candidate, instance_index, instance, seed, '', cost, "
      "score, worker, wall_seconds, finished_unix_ms FROM evaluations "
      "WHERE job_id=? AND evaluation_id>=? ORDER BY evaluation_id LIMIT ?");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_int64(s.s, 1, ToSql(job_id));
  sqlite3_bind_int64(s.s, 2, ToSql(from));
  sqlite3_bind_int64(s.s, 3, limit);
  std::vector<EvaluationRecord> out;
  int rc;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) out.push_back(EvaluationFromRow(s.s));
  if (rc != SQLITE_DONE) return Error("load evaluations");
  return out;
}

absl::StatusOr<std::int64_t> JobStore::CountEvaluations(std::uint64_t job_id) {
  auto p = Prepare("SELECT COUNT(*) FROM evaluations WHERE job_id=?");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_int64(s.s, 1, ToSql(job_id));
  if (sqlite3_step(s.s) != SQLITE_ROW) return Error("count evaluations");
  return sqlite3_column_int64(s.s, 0);
}

absl::Status JobStore::SaveCheckpoint(const proto::JobStatus& status,
                                      const std::string& engine_state) {
  if (absl::Status st = Exec("BEGIN IMMEDIATE"); !st.ok()) return st;
  auto p = Prepare(
      "INSERT OR REPLACE INTO checkpoints (job_id, engine_state, results, saved_unix_ms) "
      "VALUES (?,?,?,strftime('%s','now')*1000)");
  if (!p.ok()) {
    Exec("ROLLBACK").IgnoreError();
    return p.status();
  }
  {
    Stmt s{*p};
    sqlite3_bind_int64(s.s, 1, ToSql(status.job_id()));
    sqlite3_bind_blob(s.s, 2, engine_state.data(), static_cast<int>(engine_state.size()),
                      SQLITE_STATIC);
    sqlite3_bind_int64(s.s, 3, status.results());
    if (sqlite3_step(s.s) != SQLITE_DONE) {
      absl::Status err = Error("save checkpoint");
      Exec("ROLLBACK").IgnoreError();
      return err;
    }
  }
  if (absl::Status st = UpdateJob(status); !st.ok()) {
    Exec("ROLLBACK").IgnoreError();
    return st;
  }
  return Exec("COMMIT");
}

absl::Status JobStore::FinishJob(const proto::JobStatus& status) {
  if (absl::Status st = Exec("BEGIN IMMEDIATE"); !st.ok()) return st;
  absl::Status st = UpdateJob(status);
  if (auto p = st.ok() ? Prepare("DELETE FROM checkpoints WHERE job_id=?") : st; !p.ok()) {
    st = p.status();
  } else {
    Stmt s{*p};
    sqlite3_bind_int64(s.s, 1, ToSql(status.job_id()));
    if (sqlite3_step(s.s) != SQLITE_DONE) st = Error("delete checkpoint");
  }
  if (!st.ok()) {
    Exec("ROLLBACK").IgnoreError();
    return st;
  }
  return Exec("COMMIT");
}

absl::StatusOr<std::optional<std::string>> JobStore::LoadCheckpoint(std::uint64_t job_id) {
  auto p = Prepare("SELECT engine_state FROM checkpoints WHERE job_id=?");
  if (!p.ok()) return p.status();
  Stmt s{*p};
  sqlite3_bind_int64(s.s, 1, ToSql(job_id));
  int rc = sqlite3_step(s.s);
  if (rc == SQLITE_DONE) return std::optional<std::string>();
  if (rc != SQLITE_ROW) return Error("load checkpoint");
  const char* data = static_cast<const char*>(sqlite3_column_blob(s.s, 0));
  return std::optional<std::string>(std::string(data ? data : "", sqlite3_column_bytes(s.s, 0)));
}

}  // namespace shepherd::service
