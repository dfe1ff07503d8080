#pragma once
/// Expected failures as values (docs/design "Conventions"): unreadable documents, bad input.
/// Programming errors are asserts, not Errors.
#include <string>
#include <utility>
#include <variant>

namespace vecsym {

/// An expected failure: a readable message and, where known, the 1-based position in the input.
struct Error {
  std::string message_;
  int line_ = 0;    ///< 0 when unknown
  int column_ = 0;  ///< 0 when unknown
};

/// A value or an Error (a minimal std::expected for C++20).
template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}          // NOLINT: implicit by design
  Expected(Error error) : v_(std::move(error)) {}      // NOLINT: implicit by design
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

}  // namespace vecsym
