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

/// A result code with a human-readable message. `ok()` is true for success. [[nodiscard]]: a
/// call whose Status is dropped unread does not compile warning-free.
struct [[nodiscard]] Status {
  StatusCode code = StatusCode::ok;
  std::string message;
  [[nodiscard]] bool ok() const { return code == StatusCode::ok; }
  static Status success() { return {}; }
  static Status error(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

namespace detail {
/// Called by Result's accessors on an error (`error`; null for a variant left valueless by an
/// exception): writes "dem: Result::value() called on an error: <message>" to stderr and calls
/// std::abort(), in every build type. Never returns.
[[noreturn]] void result_access_failed(const Status* error) noexcept;
}  // namespace detail

/// Either a value or an error Status (never both).
///
/// Precondition of value(), operator* and operator->: ok(). Reading the value of an error is a
/// bug in the calling code, not an error the library reports: it is not a C++ exception (the
/// library throws nothing across its API) and not undefined behaviour either. It prints the
/// error's message to stderr and aborts the process, in debug and release builds alike. Check
/// ok() (or the explicit bool conversion) first, or read status().
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}       // NOLINT: implicit by design
  Result(Status error) : v_(std::move(error)) {}  // NOLINT
  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] T& value() & { return checked(); }
  [[nodiscard]] const T& value() const& { return checked(); }
  [[nodiscard]] T&& value() && { return std::move(checked()); }
  T* operator->() { return &checked(); }
  const T* operator->() const { return &checked(); }
  T& operator*() & { return checked(); }
  const T& operator*() const& { return checked(); }
  /// The error; a success Status when ok().
  [[nodiscard]] Status status() const {
    if (const Status* s = std::get_if<Status>(&v_)) return *s;
    return ok() ? Status{} : Status{StatusCode::internal_error, "result holds neither a value nor a status"};
  }

 private:
  T& checked() {
    if (T* v = std::get_if<T>(&v_)) return *v;
    detail::result_access_failed(std::get_if<Status>(&v_));
  }
  const T& checked() const {
    if (const T* v = std::get_if<T>(&v_)) return *v;
    detail::result_access_failed(std::get_if<Status>(&v_));
  }
  std::variant<T, Status> v_;
};

}  // namespace dem
