#include <algorithm>
#include <chrono>

#include <spdlog/spdlog.h>

#include <analytics/recorder.h>
#include <core/catch_all.h>

namespace gf::analytics {
namespace {

constexpr size_t kBatch = 500;
constexpr auto kInterval = std::chrono::milliseconds(50);

}  // namespace

core::Result<std::unique_ptr<Recorder>> Recorder::Open(const std::filesystem::path& path) {
  auto db = Database::Open(path);
  if (!db.ok()) return db.status();
  return std::unique_ptr<Recorder>(new Recorder(std::move(db).value()));
}

Recorder::Recorder(std::unique_ptr<Database> db)
    : db_(std::move(db)), thread_([this] { Loop(); }) {}

Recorder::~Recorder() {
  Flush();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Recorder::Execute(std::string sql, Row args) {
  bool full = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({std::move(sql), std::move(args)});
    ++enqueued_;
    peak_backlog_ = std::max(peak_backlog_, enqueued_ - done_);
    full = queue_.size() >= kBatch;
  }
  if (full) wake_.notify_one();
}

void Recorder::Flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  const uint64_t target = enqueued_;
  wake_.notify_one();
  flushed_.wait(lock, [&] { return done_ >= target; });
}

uint64_t Recorder::failures() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failures_;
}

uint64_t Recorder::committed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

Recorder::Backlog Recorder::TakeBacklog() {
  std::lock_guard<std::mutex> lock(mutex_);
  Backlog b{enqueued_ - done_, peak_backlog_};
  peak_backlog_ = b.now;
  return b;
}

void Recorder::Write(const std::deque<Statement>& batch, uint64_t& failed, size_t& executed) {
  db_->Begin();
  for (const Statement& s : batch) {
    if (core::Status st = db_->Execute(s.sql, s.args); !st.ok()) {
      ++failed;
      spdlog::error("recording failed: {}", st.message());
    }
    ++executed;
  }
  if (core::Status st = db_->Commit(); !st.ok())
    spdlog::error("recording: commit failed: {}", st.message());
}

void Recorder::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait_for(lock, kInterval, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) {
      if (stop_) return;
      continue;
    }
    std::deque<Statement> batch;
    batch.swap(queue_);
    lock.unlock();
    uint64_t failed = 0;
    size_t executed = 0;
    // The thread's top level: when writing a batch throws (out of memory, say), what was written
    // is committed, the statements whose fate is unknown (the one that threw and those after it)
    // are counted as failed, and the recorder goes on with the next batch.
    if (const std::optional<std::string> broke =
            core::CatchAll([&] { Write(batch, failed, executed); })) {
      failed += batch.size() - executed;
      spdlog::error("recording: writing a batch of {} statements failed after {}: {}", batch.size(),
                    executed, *broke);
      (void)core::CatchAll([&] { (void)db_->Commit(); });
    }
    lock.lock();
    done_ += batch.size();
    failures_ += failed;
    flushed_.notify_all();
  }
}

}  // namespace gf::analytics
