#pragma once
#include <stdexcept>

namespace gcstream::suite {

// Every suite failure: one line naming the file, the run or the key, and why.
class SuiteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gcstream::suite
