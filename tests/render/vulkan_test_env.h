#pragma once
// Shared by the render tests: scoped environment variables, and the context every test uses
// (lavapipe with the validation layer, whose counted messages must stay at zero).
#include <cstdlib>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "coif/render/vulkan_context.h"

namespace coif::render::testing {

/// Sets (or with nullopt unsets) an environment variable for the scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value->c_str(), 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_.c_str(), old_->c_str(), 1);
    else
      unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

/// Options for lavapipe with validation (and synchronization validation) on.
ContextOptions validated_lavapipe_options(std::shared_ptr<ValidationLog> log);

/// Every counted validation message, one per line, for assertion output.
std::string describe(const ValidationLog& log);

}  // namespace coif::render::testing
