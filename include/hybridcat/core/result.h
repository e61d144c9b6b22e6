#pragma once

#include <cassert>
#include <stdexcept>
#include <utility>
#include <variant>

#include "hybridcat/core/error.h"

namespace hybridcat {

/// Thrown only when a caller reads the value of a Result that holds an Error: a logic error in
/// the caller, never a consequence of bad input.
class BadResultAccess : public std::logic_error {
 public:
  explicit BadResultAccess(const Error& error)
      : std::logic_error("value() on a failed Result: " + error.message) {}
};

/// Either a value or an Error. Used for everything that can fail on real input (objects,
/// rewards, parameters, files); exceptions are kept for broken invariants.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit on purpose
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit on purpose

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    if (!ok()) throw BadResultAccess(error());
    return std::get<T>(state_);
  }
  T& value() & {
    if (!ok()) throw BadResultAccess(error());
    return std::get<T>(state_);
  }
  T&& value() && {
    if (!ok()) throw BadResultAccess(error());
    return std::get<T>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  /// The error; only meaningful when !ok().
  const Error& error() const {
    assert(!ok());
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

/// Result of an operation that returns nothing but may fail.
struct Ok {
  bool operator==(const Ok&) const = default;
};
using Status = Result<Ok>;

}  // namespace hybridcat
