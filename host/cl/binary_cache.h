#pragma once
#include <optional>
#include <string>
#include <vector>

namespace gcstream::cl {

// On-disk store of compiled program binaries, one file per key.
// The directory is $GCSTREAM_CACHE_DIR, else $XDG_CACHE_HOME/gcstream, else
// ~/.cache/gcstream; GCSTREAM_CACHE_DIR=off disables the cache.
class BinaryCache {
 public:
  BinaryCache();
  bool enabled() const { return !dir_.empty(); }
  const std::string& directory() const { return dir_; }

  std::optional<std::vector<unsigned char>> load(const std::string& key) const;
  // Written to a temporary file and renamed, so a concurrent reader never sees half a file.
  // Failures are ignored: the cache is an optimisation.
  void store(const std::string& key, const std::vector<unsigned char>& binary) const;

  // A stable 64-bit FNV-1a digest, as 16 hex digits, for cache keys.
  static std::string digest(const std::string& text);

 private:
  std::string path(const std::string& key) const;
  std::string dir_;
};

}  // namespace gcstream::cl
