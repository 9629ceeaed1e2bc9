// The folder a run writes its results into (`gig run -o DIR`).
//
// Opening it, before anything is solved, checks that it is a folder that can
// be written (creating it when missing), takes an exclusive lock on
// DIR/.gig-run.lock (flock; a second run into the same folder fails at once,
// naming the process that holds it) and removes temporary files that a
// killed run left behind. Publishing writes steps.csv and run.json to
// unnamed temporary files first (O_TMPFILE; a uniquely named
// "<name>.tmp-<pid>-<n>" where the file system has none), flushes them to
// disk, then renames steps.csv and run.json into place, run.json last: it
// records steps.csv's size and checksum (steps_csv), so a pair from two
// different runs is detected (ResultPairProblem). A failed write removes its
// temporary files and leaves the previous results as they were.
#pragma once

#include <string>

#include "gig/error.h"
#include "gig/game.h"

namespace gig {

// The output folder cannot be used (bad -o: exit status 2).
class GIG_API OutputError : public Error {
 public:
  using Error::Error;
  ~OutputError() override;
};

class GIG_API OutputFolder {
 public:
  // Throws OutputError when `dir` is empty, not a folder, cannot be created
  // or written, or is locked by another run.
  explicit OutputFolder(std::string dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  // Adds result["steps_csv"] (StepsTableRecord of `csv`) and publishes the
  // pair. Throws Error (with the system's reason, e.g. "No space left on
  // device") when it cannot; the folder then holds what it held before.
  void Publish(const Json& result, const std::string& csv) const;

 private:
  void RemoveStaleTemporaries() const;
  std::string dir_;
  int lock_fd_ = -1;
};

// The file name of the lock inside an output folder.
inline constexpr const char* kLockFileName = ".gig-run.lock";

// Writes `content` to `path` via a temporary file (unique to this process)
// and a rename; the temporary file is gone afterwards, whatever happened.
// Throws OutputError, before anything is written, when `path` is neither a
// regular file nor missing (CheckOutputFile): a rename would replace a
// device, a FIFO or a symbolic link to one.
GIG_API void WriteFileAtomically(const std::string& path, const std::string& content);

// For a command's -o FILE, before any work: throws OutputError naming `path`
// and what it is when it is neither a regular file nor missing, or when its
// folder is not a folder, or missing (unless the command makes it).
GIG_API void CheckOutputFile(const std::string& path, bool folder_must_exist = true);
// For a command's -o DIR, before any work: throws OutputError naming `path`
// when it is neither a folder nor missing.
GIG_API void CheckOutputFolderPath(const std::string& path);
// CheckOutputFolderPath, then makes the folder (and its parents) when
// missing; OutputError with the system's reason when it cannot.
GIG_API void MakeOutputFolder(const std::string& path);

// Writes all of `data` to the open file `fd`; `name` names it in errors,
// which carry the system's reason. Throws Error.
GIG_API void WriteAll(int fd, const std::string& data, const std::string& name);

}  // namespace gig
