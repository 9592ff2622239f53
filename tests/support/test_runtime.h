#pragma once
#include <memory>

#include "cl/runtime.h"

namespace gcstream::test {

// The device the tests run on: $GCSTREAM_DEVICE, else the default (PoCL on CI),
// opened once per test process.
std::shared_ptr<cl::Runtime> runtime();

}  // namespace gcstream::test
