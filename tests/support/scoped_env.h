// An environment variable set (or unset) for one scope and restored after it, for
// tests of settings read from the environment (device choice, the binary cache).
#pragma once
#include <cstdlib>
#include <string>

namespace gcstream::test {

class ScopedEnv {
 public:
  // value nullptr unsets the variable for the scope.
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { had_ ? setenv(name_.c_str(), old_.c_str(), 1) : unsetenv(name_.c_str()); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_, old_;
  bool had_ = false;
};

}  // namespace gcstream::test
