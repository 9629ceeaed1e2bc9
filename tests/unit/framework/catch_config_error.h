// Runs a callable that must throw a ConfigError and returns the error, so that
// tests can check its path, line and message.
#pragma once

#include <gtest/gtest.h>

#include <functional>

#include "gig/error.h"

namespace gig::testing {

inline ConfigError Catch(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return ConfigError("<none>", "<none>");
}

}  // namespace gig::testing
