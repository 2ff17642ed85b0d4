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

/// Appends `c` to `out` as a one-line error message shows it: \n, \r, \t, \xNN for the other
/// control characters, itself otherwise.
inline void appendEscaped(std::string& out, char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  if (c == '\n') out += "\\n";
  else if (c == '\r') out += "\\r";
  else if (c == '\t') out += "\\t";
  else if (u < 0x20 || u == 0x7f) out += std::string("\\x") + kHex[u >> 4] + kHex[u & 0xf];
  else out += c;
}

/// An error with `message` kept on one line whatever text it quotes: a path or a value from
/// the user's file may hold a line break (a world file naming a camera file whose name holds
/// a carriage return: found by fuzz_world). Control characters are escaped (appendEscaped).
inline Error makeError(std::string message) {
  bool clean = true;
  for (const char c : message) clean = clean && static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
  if (clean) return Error{std::move(message)};
  std::string out;
  out.reserve(message.size() + 8);
  for (const char c : message) appendEscaped(out, c);
  return Error{std::move(out)};
}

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
