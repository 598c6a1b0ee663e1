// Status and Result<T>: how expected failures travel (bad files, bad messages, I/O errors).
// A Status is either OK or carries a message meant for a user: which file, which field, what was
// expected. Broken invariants are not Statuses; they abort through GF_CHECK (core/check.h).
#pragma once

#include <string>
#include <utility>
#include <variant>

#include <core/check.h>

namespace gf::core {

class Status {
 public:
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return !failed_; }
  const std::string& message() const { return message_; }

 private:
  Status() = default;
  explicit Status(std::string message) : failed_(true), message_(std::move(message)) {}

  bool failed_ = false;
  std::string message_;
};

// Holds a value or a failed Status. Accessing the value of a failed Result aborts.
template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}  // NOLINT: implicit by design, like std::expected
  Result(Status status) : data_(std::move(status)) {  // NOLINT
    GF_CHECK(!std::get<Status>(data_).ok(), "a Result needs a value or a failed Status");
  }

  bool ok() const { return std::holds_alternative<T>(data_); }
  const Status& status() const {
    static const Status kOk = Status::Ok();
    return ok() ? kOk : std::get<Status>(data_);
  }
  const std::string& message() const { return status().message(); }

  T& value() & {
    GF_CHECK(ok(), "value() of a failed Result: " + message());
    return std::get<T>(data_);
  }
  const T& value() const& {
    GF_CHECK(ok(), "value() of a failed Result: " + message());
    return std::get<T>(data_);
  }
  T&& value() && {
    GF_CHECK(ok(), "value() of a failed Result: " + message());
    return std::get<T>(std::move(data_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> data_;
};

}  // namespace gf::core
