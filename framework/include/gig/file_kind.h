// What kind of file is at a path, for commands that read or replace one: a
// FIFO would block an open forever, a device never ends, and a rename onto
// /dev/full replaces the device itself. gig reads and replaces regular files
// only.
#pragma once

#include <cstddef>
#include <string>

#include "gig/error.h"

namespace gig {

// What is at `path`, after symbolic links, when it is neither a regular file
// nor missing: "a folder", "a FIFO", "a character device", "a block device",
// "a socket"; "" for a regular file or nothing (a dangling link included).
GIG_API std::string NonRegularKind(const std::string& path);

// A file that cannot be read (bad input: exit status 2).
class GIG_API InputFileError : public Error {
 public:
  InputFileError(const std::string& path, const std::string& reason);
  ~InputFileError() override;
  const std::string& reason() const { return reason_; }  // e.g. "it is a FIFO, not a regular file"

 private:
  std::string reason_;
};

// The first `limit` + 1 bytes of the regular file at `path` (more than
// `limit` means too large: the caller says so). Opened without blocking and
// checked with fstat before anything is read; throws InputFileError for
// anything but a regular file, or with the system's reason.
GIG_API std::string ReadRegularFile(const std::string& path, std::size_t limit);

}  // namespace gig
