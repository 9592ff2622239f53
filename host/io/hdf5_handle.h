#pragma once
// Small RAII helpers shared by the HDF5 readers and writers (snapshots, checkpoints).
#include <hdf5.h>

#include <stdexcept>
#include <string>

namespace gcstream::io::h5 {

// Every failure becomes one line: "<prefix>: <what>", the prefix naming the file.
struct Ctx {
  std::string prefix;
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(prefix + ": " + what); }
  hid_t id(hid_t id, const std::string& what) const {
    if (id < 0) fail(what);
    return id;
  }
  void ok(herr_t status, const std::string& what) const {
    if (status < 0) fail(what);
  }
};

// Owns one HDF5 identifier; closes it silently on unwinding (errors already thrown).
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  operator hid_t() const { return id_; }
  // Explicit close for the file, whose close flushes and can fail.
  herr_t close() {
    herr_t r = id_ >= 0 ? close_(id_) : 0;
    id_ = -1;
    return r;
  }

 private:
  void reset() {
    if (id_ >= 0) close_(id_);
    id_ = -1;
  }
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

}  // namespace gcstream::io::h5
