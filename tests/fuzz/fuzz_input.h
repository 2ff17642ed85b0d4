#pragma once
// What every fuzz target shares: its input as a file (the project's readers take a path, as
// a user gives one) and the project's promise for bad input, checked on every error (one
// non-empty line), so that a multi-line or empty message is a finding like a crash.

#include <cstddef>
#include <cstdint>
#include <string>

#include "airground/core/result.h"

namespace airground::fuzz {

/// Writes the input to `name` in this process's own temporary folder and returns its path.
std::string writeInputFile(const std::string& name, const std::uint8_t* data, std::size_t size);

/// Aborts (a finding for libFuzzer and for the replay test) when `error` breaks the
/// one-line rule, printing it first.
void expectOneLineError(const Error& error, const char* what);

template <class T>
void expectOkOrOneLineError(const Result<T>& result, const char* what) {
  if (!result) expectOneLineError(result.error(), what);
}

}  // namespace airground::fuzz
