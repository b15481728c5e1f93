#pragma once
// Bad input (the third error tier): functions that can fail because of what a
// user gave them return Result<T>, holding either a value or a one-line
// message a user can act on ("scene.gltf: nodes[3]: ...").
#include <string>
#include <utility>
#include <variant>

#include "core/assert.h"

namespace penumbra {

struct Error {
  std::string message;
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & {
    PENUMBRA_ASSERT(ok(), "Result::value() on an error: " + error().message);
    return std::get<T>(state_);
  }
  const T& value() const& {
    PENUMBRA_ASSERT(ok(), "Result::value() on an error: " + error().message);
    return std::get<T>(state_);
  }
  T&& value() && {
    PENUMBRA_ASSERT(ok(), "Result::value() on an error: " + error().message);
    return std::get<T>(std::move(state_));
  }
  const Error& error() const {
    static const Error none{"(no error)"};
    return ok() ? none : std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

struct Ok {};
using Status = Result<Ok>;

}  // namespace penumbra
