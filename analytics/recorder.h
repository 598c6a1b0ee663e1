// Recorder: writes to the database off the hot path. Callers enqueue statements (never blocking on
// SQLite); one thread owns its own connection and commits them in batches - every 50 ms or 500
// statements - in single transactions. Flush() waits until everything enqueued so far is committed;
// the destructor flushes. A failed statement is logged and counted; the rest of its batch is kept.
// Thread-safe.
#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <analytics/database.h>

namespace gf::analytics {

class Recorder {
 public:
  static core::Result<std::unique_ptr<Recorder>> Open(const std::filesystem::path& path);
  ~Recorder();

  void Execute(std::string sql, Row args = {});
  void Flush();
  uint64_t failures() const;
  uint64_t committed() const;
  // Statements enqueued and not yet committed: now, and the most at any moment since the
  // previous call (whether the recorder keeps up; one reader at a time).
  struct Backlog {
    uint64_t now = 0;
    uint64_t peak = 0;
  };
  Backlog TakeBacklog();

 private:
  explicit Recorder(std::unique_ptr<Database> db);
  struct Statement {
    std::string sql;
    Row args;
  };

  // The writer thread: takes the queue in batches and writes each (Write) until stopped.
  void Loop();
  // Writes `batch` in one transaction, counting the statements executed (ok or not) in `executed`
  // and those that failed in `failed`, so that after a throw both are still true.
  void Write(const std::deque<Statement>& batch, uint64_t& failed, size_t& executed);

  std::unique_ptr<Database> db_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable flushed_;
  std::deque<Statement> queue_;
  uint64_t enqueued_ = 0;
  uint64_t done_ = 0;
  uint64_t failures_ = 0;
  uint64_t peak_backlog_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace gf::analytics
