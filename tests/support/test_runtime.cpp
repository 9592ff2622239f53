#include "support/test_runtime.h"

namespace gcstream::test {

std::shared_ptr<cl::Runtime> runtime() {
  static std::shared_ptr<cl::Runtime> rt = cl::Runtime::open("");
  return rt;
}

}  // namespace gcstream::test
