#pragma once
// Result<T>: a value or a one-line error message that names the file, line, field or
// argument at fault. C++17 has no std::expected (ViSP 3.5 headers do not build as C++20+),
// so this is the smallest stand-in: functions that can fail on user input return it and
// never abort; the command line prints error().message and exits non-zero.

#include <string>
#include <utility>
#include <variant>

namespace airground {

struct Error {
  std::string message;  ///< one line, e.g. "camera.xml:12: field 'px' is not a number"
};

template <class T>
class Result {
public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}      // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { return std::get<Error>(v_); }

private:
  std::variant<T, Error> v_;
};

/// Result of an operation that yields nothing but may fail.
using Status = Result<std::monostate>;
inline Status okStatus() { return Status(std::monostate{}); }

inline Error makeError(std::string message) { return Error{std::move(message)}; }

/// A library's exception message on one line: OpenCV's span several ("OpenCV(4.6.0)
/// file:line: error: (-4:...) ... in function '...'\n"), which would break the one-line
/// error rule.
inline std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace airground
