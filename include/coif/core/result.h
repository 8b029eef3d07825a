#pragma once
// Errors as values (in the manner of vk-bootstrap's Result<T>): a stage that can fail on the
// user's input returns Result<T>; the message is written for the user and names the file, the
// field and the fix.
#include <cassert>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace coif {

/// What kind of failure, which decides the process exit status and how the GUI reports it.
enum class ErrorKind {
  BadInput,   ///< the user's file or parameter is wrong; exit status 1
  NotFound,   ///< a file the input names does not exist; exit status 1
  Io,         ///< the operating system refused a read or write; exit status 1
  Cancelled,  ///< the user cancelled a long operation; exit status 1
  Internal,   ///< a bug or an environment failure (no Vulkan device...); exit status 2
};

std::string_view to_string(ErrorKind kind);

struct Error {
  ErrorKind kind = ErrorKind::Internal;
  std::string message;  ///< complete sentence(s) for the user: what, where, how to fix

  /// Prefixes the message with context, e.g. the file being read: "head.obj: <message>".
  Error& prepend(std::string_view context);
};

Error bad_input(std::string message);
Error not_found(std::string message);
Error io_error(std::string message);
Error internal_error(std::string message);
Error cancelled(std::string message = "cancelled by the user");

/// A value or an Error. Deliberately small: has_value/value/error, operator bool, and
/// `COIF_TRY` for early return.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  T& value() & { assert(has_value()); return std::get<0>(v_); }
  const T& value() const& { assert(has_value()); return std::get<0>(v_); }
  T&& value() && { assert(has_value()); return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { assert(!has_value()); return std::get<1>(v_); }
  Error& error() { assert(!has_value()); return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// Result of an operation with no value.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : e_(std::move(error)) {}
  bool has_value() const { return !e_.has_value(); }
  explicit operator bool() const { return has_value(); }
  const Error& error() const { assert(e_); return *e_; }
  Error& error() { assert(e_); return *e_; }

 private:
  std::optional<Error> e_;
};

using Status = Result<void>;

}  // namespace coif

/// Evaluates a Result expression; on error returns the error from the enclosing function.
#define COIF_TRY(expr)                                   \
  do {                                                   \
    auto&& coif_try_result_ = (expr);                    \
    if (!coif_try_result_) return coif_try_result_.error(); \
  } while (0)
