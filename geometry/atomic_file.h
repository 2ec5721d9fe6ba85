#pragma once
// Writing a file so that an interrupted run never leaves it truncated: the bytes go to a
// temporary file in the same directory, are flushed to disk, and the temporary is renamed
// over the target (rename is atomic within a file system). A reader, or a second writer
// filling the same cache, sees either the old file or a complete new one.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace packbot::geometry {

/// A file could not be written. what() names the file, the system's reason and what to do.
/// The target is unchanged and no temporary file is left behind.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `contents` to `path` atomically (temporary ".NAME.tmp.PID.N" next to it, fsync,
/// rename). `what` names the file's kind in messages ("plan", "PNG"). Throws FileWriteError
/// when the directory is missing or unwritable, `path` is a directory, or the disk is full.
void WriteFileAtomically(const std::string& path, std::string_view contents,
                         const std::string& what = "file");

/// Checks, before any work is done, that WriteFileAtomically(path, ...) could write `path`:
/// creates and removes a temporary file next to it. Throws FileWriteError as it would.
void CheckFileWritable(const std::string& path, const std::string& what = "file");

/// Creates directory `dir` (and its parents) if needed and checks files can be written in
/// it. Throws FileWriteError naming `what` and the reason (a file in the way, no permission).
void PrepareOutputDirectory(const std::string& dir, const std::string& what = "output directory");

namespace internal {
/// WriteFileAtomically that calls `after_chunk(bytes_written)` after each chunk of
/// `chunk_bytes` reaches the temporary file: lets a test kill the writer mid-write.
void WriteFileAtomicallyInChunks(const std::string& path, std::string_view contents,
                                 const std::string& what, std::size_t chunk_bytes,
                                 const std::function<void(std::size_t)>& after_chunk);
}  // namespace internal

}  // namespace packbot::geometry
