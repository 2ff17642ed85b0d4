#pragma once
// Parameter checks shared by the control library: each returns a one-line error that
// names the field.

#include <Eigen/Core>

#include <cmath>
#include <sstream>
#include <string>

#include "airground/core/result.h"

namespace airground::control::detail {

inline std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

inline Status requirePositive(const std::string& field, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    return makeError(field + ": must be positive and finite, got " + formatNumber(value));
  return okStatus();
}

inline Status requireNonNegative(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0)
    return makeError(field + ": must be non-negative and finite, got " + formatNumber(value));
  return okStatus();
}

inline Status requireFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) return makeError(field + ": must be finite, got " + formatNumber(value));
  return okStatus();
}

template <class Derived>
Status requirePositive(const std::string& field, const Eigen::MatrixBase<Derived>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    Status s = requirePositive(field + "[" + std::to_string(i) + "]", values(i));
    if (!s) return s;
  }
  return okStatus();
}

template <class Derived>
Status requireFinite(const std::string& field, const Eigen::MatrixBase<Derived>& values) {
  if (!values.allFinite()) return makeError(field + ": must be finite");
  return okStatus();
}

}  // namespace airground::control::detail
