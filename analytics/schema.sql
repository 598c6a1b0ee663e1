-- guidefleet database schema, version 1 (docs/schema.md). Times are ns since the Unix epoch.
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS experiments (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  file TEXT,
  config TEXT NOT NULL,
  seed INTEGER NOT NULL,
  started_ns INTEGER NOT NULL,
  finished_ns INTEGER,
  status TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS conditions (
  id INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments(id),
  name TEXT NOT NULL,
  robots INTEGER NOT NULL,
  guidance TEXT NOT NULL,
  planner TEXT NOT NULL,
  time_limit_s REAL NOT NULL,
  push_time_limit_s REAL NOT NULL,
  budget_clock TEXT NOT NULL,
  operator_kind TEXT NOT NULL,
  policy TEXT NOT NULL,
  physics TEXT NOT NULL DEFAULT 'fast',  -- core::kPhysicsNames (schema 3)
  UNIQUE (experiment_id, name));
CREATE TABLE IF NOT EXISTS workers (
  id INTEGER PRIMARY KEY,
  experiment_id INTEGER REFERENCES experiments(id),
  robot_id TEXT NOT NULL,
  backend TEXT,
  version TEXT,
  pid INTEGER,
  joined_ns INTEGER NOT NULL,
  lost_ns INTEGER,
  clock_offset_s REAL);
CREATE TABLE IF NOT EXISTS jobs (
  id TEXT PRIMARY KEY,
  experiment_id INTEGER REFERENCES experiments(id),
  condition_id INTEGER REFERENCES conditions(id),
  group_index INTEGER NOT NULL,
  repetition INTEGER NOT NULL,
  scene_name TEXT NOT NULL,
  scene_json TEXT NOT NULL,
  seed INTEGER NOT NULL,
  status TEXT NOT NULL,           -- pending, running, done, interrupted
  robot_id TEXT,
  attempts INTEGER NOT NULL DEFAULT 0,
  assigned_ns INTEGER,
  finished_ns INTEGER);
CREATE TABLE IF NOT EXISTS job_results (
  job_id TEXT NOT NULL REFERENCES jobs(id),
  attempt INTEGER NOT NULL,
  robot_id TEXT NOT NULL,
  success INTEGER NOT NULL,
  failure TEXT,
  planning_time_s REAL NOT NULL,
  guidance_time_s REAL NOT NULL,
  idle_time_s REAL NOT NULL,
  actions_proposed INTEGER NOT NULL,
  actions_succeeded INTEGER NOT NULL,
  result_json TEXT NOT NULL,
  recorded_ns INTEGER NOT NULL,
  PRIMARY KEY (job_id, attempt));
CREATE TABLE IF NOT EXISTS job_interruptions (
  id INTEGER PRIMARY KEY,
  job_id TEXT NOT NULL REFERENCES jobs(id),
  attempt INTEGER NOT NULL,
  robot_id TEXT,
  reason TEXT NOT NULL,
  at_ns INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS robot_states (
  id INTEGER PRIMARY KEY,
  robot_id TEXT NOT NULL,
  job_id TEXT,
  state TEXT NOT NULL,            -- idle, planning, executing, waiting, done
  phase TEXT,
  start_ns INTEGER NOT NULL,
  end_ns INTEGER);
CREATE TABLE IF NOT EXISTS guidance_requests (
  request_id TEXT PRIMARY KEY,
  job_id TEXT,
  robot_id TEXT NOT NULL,
  time_left_s REAL,
  actions_so_far INTEGER,
  created_ns INTEGER NOT NULL,    -- the robot asked
  shown_ns INTEGER,               -- first offered to an operator (drawn or fetched)
  drawn_ns INTEGER,               -- first drawn on a terminal page (the page's report)
  claimed_ns INTEGER,             -- an operator took it
  answered_ns INTEGER,            -- the operator decided
  delivered_ns INTEGER,           -- the answer was sent to the robot
  resolved_ns INTEGER,            -- the robot reported the action's outcome
  withdrawn_ns INTEGER,
  withdraw_reason TEXT,
  operator_id TEXT,
  answer_json TEXT,
  outcome TEXT);
-- Claims that ended without an answer (given back, put off, lapsed, or the request withdrawn or
-- expired while held): operator time that no answer shows (schema version 6).
CREATE TABLE IF NOT EXISTS unanswered_claims (
  id INTEGER PRIMARY KEY,
  request_id TEXT NOT NULL,
  operator_id TEXT NOT NULL,
  claimed_ns INTEGER NOT NULL,
  released_ns INTEGER NOT NULL,
  why TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS unanswered_claims_by_request ON unanswered_claims (request_id);
CREATE TABLE IF NOT EXISTS actions (
  id INTEGER PRIMARY KEY,
  job_id TEXT NOT NULL,
  robot_id TEXT NOT NULL,
  request_id TEXT,
  action_json TEXT NOT NULL,
  outcome TEXT,
  planning_time_s REAL,
  recorded_ns INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS planning_calls (
  id INTEGER PRIMARY KEY,
  job_id TEXT NOT NULL,
  robot_id TEXT NOT NULL,
  phase TEXT NOT NULL,            -- approach, push, reach
  planner TEXT NOT NULL,
  duration_s REAL NOT NULL,
  result TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS events (
  id INTEGER PRIMARY KEY,
  at_ns INTEGER NOT NULL,
  kind TEXT NOT NULL,
  robot_id TEXT,
  job_id TEXT,
  detail TEXT);
CREATE INDEX IF NOT EXISTS jobs_by_experiment ON jobs (experiment_id, status);
CREATE INDEX IF NOT EXISTS requests_by_job ON guidance_requests (job_id);
CREATE INDEX IF NOT EXISTS states_by_robot ON robot_states (robot_id, start_ns);
-- Jobs handed to a running `guidefleet serve` by `guidefleet submit`.
CREATE TABLE IF NOT EXISTS submissions (
  id INTEGER PRIMARY KEY,
  submitted_ns INTEGER NOT NULL,
  scene_name TEXT NOT NULL,
  scene_json TEXT NOT NULL,
  guidance TEXT NOT NULL,
  planner TEXT NOT NULL,
  time_limit_s REAL NOT NULL,
  push_time_limit_s REAL NOT NULL,
  budget_clock TEXT NOT NULL,
  seed INTEGER NOT NULL,
  status TEXT NOT NULL,           -- queued, taken, refused
  physics TEXT NOT NULL DEFAULT 'fast',  -- core::kPhysicsNames (schema 3)
  job_id TEXT);
-- The queued submissions alone, which `serve` reads every half second: without it, each read
-- walks every submission ever made and its scene (schema 5).
CREATE INDEX IF NOT EXISTS submissions_queued ON submissions (id) WHERE status = 'queued';
