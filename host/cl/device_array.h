#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "cl/error.h"
#include "cl/runtime.h"

namespace gcstream::cl {

// Throws the engine's out-of-memory message for a buffer of `bytes` named `what`.
[[noreturn]] void throw_allocation_failure(const Runtime& rt, std::size_t bytes, const std::string& what,
                                           const std::string& detail);

// A typed device buffer of n elements (RAII through cl::Buffer). Allocation failures
// name the buffer and its size instead of a bare error code.
template <class T>
class DeviceArray {
 public:
  DeviceArray() = default;
  DeviceArray(Runtime& rt, std::size_t n, const std::string& what) : size_(n), what_(what) {
    const std::size_t bytes = sizeof(T) * (n == 0 ? 1 : n);  // zero-size buffers are invalid
    if (bytes > rt.info().max_allocation)
      throw_allocation_failure(rt, bytes, what, "larger than the device's largest allocation");
    try {
      buffer_ = ::cl::Buffer(rt.context(), CL_MEM_READ_WRITE, bytes);
    } catch (const ::cl::Error& e) {
      throw_allocation_failure(rt, bytes, what, error_name(e.err()));
    }
  }

  std::size_t size() const { return size_; }
  const ::cl::Buffer& buffer() const { return buffer_; }
  ::cl::Buffer& buffer() { return buffer_; }

  void write(Runtime& rt, const T* data, std::size_t count, std::size_t offset = 0) {
    if (count == 0) return;
    checked("writing " + what_, [&] {
      rt.queue().enqueueWriteBuffer(buffer_, CL_TRUE, offset * sizeof(T), count * sizeof(T), data);
    });
  }
  void write(Runtime& rt, const std::vector<T>& data) { write(rt, data.data(), data.size()); }

  void read(Runtime& rt, T* data, std::size_t count, std::size_t offset = 0) const {
    if (count == 0) return;
    checked("reading " + what_, [&] {
      rt.queue().enqueueReadBuffer(buffer_, CL_TRUE, offset * sizeof(T), count * sizeof(T), data);
    });
  }
  std::vector<T> read(Runtime& rt) const {
    std::vector<T> out(size_);
    read(rt, out.data(), size_);
    return out;
  }

 private:
  ::cl::Buffer buffer_;
  std::size_t size_ = 0;
  std::string what_;
};

}  // namespace gcstream::cl
