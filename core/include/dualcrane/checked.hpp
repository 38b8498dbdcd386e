// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A value that passed its type's one validate(). Only the check() functions (declared beside
// each type: params.hpp, simulation.hpp, config.hpp) and projections of an already checked
// value make one, so a function taking a Checked<T> does not validate it again. Down the one
// call path of a case (run_case: periods of the plant and the design, the shaper, the
// simulation) the crane's parameters were once validated at every step; now the case's
// boundary checks them once and passes the checked value down.

#include <utility>

namespace dualcrane {

template <class T>
class Checked;

namespace detail {
// The one door to Checked: used by the check() functions after validate() found nothing.
struct CheckedDoor {
  template <class T>
  static Checked<T> admit(T v) {
    return Checked<T>(std::move(v));
  }
};
}  // namespace detail

template <class T>
class Checked {
 public:
  const T& get() const noexcept { return value_; }
  const T& operator*() const noexcept { return value_; }
  const T* operator->() const noexcept { return &value_; }
  // Wherever a plain T is read (a copy is unchecked again: editing it needs a new check()).
  operator const T&() const noexcept { return value_; }  // NOLINT(google-explicit-constructor)

 private:
  friend struct detail::CheckedDoor;
  explicit Checked(T v) : value_(std::move(v)) {}
  T value_;
};

}  // namespace dualcrane
