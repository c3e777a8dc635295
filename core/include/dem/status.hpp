// Errors as values: the library never prints, throws across its API or aborts.
#pragma once
#include <string>
#include <utility>
#include <variant>

namespace dem {

enum class StatusCode {
  ok = 0,
  invalid_parameter,    ///< a parameter is outside its allowed range; the message names it
  invalid_state,        ///< the call is not allowed in the world's current state
  non_finite_state,     ///< a NaN or Inf appeared; the message names particle id, step, quantity
  time_step_too_large,  ///< fewer than 3 steps per stiffest quarter-period (and not overridden)
  out_of_memory,
  internal_error,
};

/// A result code with a human-readable message. `ok()` is true for success.
struct Status {
  StatusCode code = StatusCode::ok;
  std::string message;
  [[nodiscard]] bool ok() const { return code == StatusCode::ok; }
  static Status success() { return {}; }
  static Status error(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

/// Either a value or an error Status (never both).
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}       // NOLINT: implicit by design
  Result(Status error) : v_(std::move(error)) {}  // NOLINT
  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &std::get<T>(v_); }
  const T* operator->() const { return &std::get<T>(v_); }
  T& operator*() & { return std::get<T>(v_); }
  const T& operator*() const& { return std::get<T>(v_); }
  /// The error; a success Status when ok().
  [[nodiscard]] Status status() const { return ok() ? Status{} : std::get<Status>(v_); }

 private:
  std::variant<T, Status> v_;
};

}  // namespace dem
