#pragma once
// The one way run files are written: a temporary file next to the target (unique per
// process and call), written completely and synced, renamed over the target, and the
// directory synced. A reader sees the old file or the new one, never half of either;
// a failure leaves the target as it was and no temporary behind.
#include <cstddef>
#include <string>

namespace gcstream::io {

// Throws std::runtime_error with the reason alone ("cannot create temporary file X: ...",
// "directory 'D' is not writable"); callers put the file's name in front.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);
inline void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, text.data(), text.size());
}

// The same with the message "cannot write 'PATH': reason" (text files of a run directory).
void write_text_file(const std::string& path, const std::string& text);

// A path for a temporary file beside `path` (same directory, so rename is atomic).
std::string temporary_beside(const std::string& path);

// Makes renames in `dir` durable (best effort: the data itself is synced before).
void sync_directory(const std::string& dir);

// The directory part of a path ("." for a bare name).
std::string directory_of(const std::string& path);

}  // namespace gcstream::io
