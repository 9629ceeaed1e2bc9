#include "gig/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>

#include "gig/file_kind.h"
#include "gig/result_pair.h"

namespace gig {

OutputError::~OutputError() = default;

namespace {

namespace fs = std::filesystem;

std::string Reason() { return std::strerror(errno); }

// "<name>.tmp-<pid>-<n>": unique per process and per file.
std::string TemporaryName(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// A file written next to its final name and renamed onto it by Commit. It is
// unnamed (O_TMPFILE) until Commit where the file system allows, so a killed
// process leaves nothing; otherwise it has a temporary name that the
// destructor removes unless Commit renamed it.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& dir, const std::string& final_path) : final_path_(final_path) {
    // Naming an unnamed file later goes through /proc/self/fd.
    if (::access("/proc/self/fd", X_OK) == 0)
      fd_ = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
    if (fd_ < 0) {  // no O_TMPFILE here: a named temporary file
      named_ = TemporaryName(final_path);
      fd_ = ::open(named_.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0644);
      if (fd_ < 0) {
        const std::string reason = Reason();
        named_.clear();
        throw Error("cannot write " + final_path + ": " + reason);
      }
    }
  }
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!named_.empty()) ::unlink(named_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  // The whole content, on disk.
  void Write(const std::string& content) {
    WriteAll(fd_, content, final_path_);
    if (::fsync(fd_) != 0) throw Error("cannot write " + final_path_ + ": " + Reason());
  }

  void Commit() {
    if (named_.empty()) {
      // Give the unnamed file a temporary name (linkat cannot replace a file).
      named_ = TemporaryName(final_path_);
      const std::string self = "/proc/self/fd/" + std::to_string(fd_);
      if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, named_.c_str(), AT_SYMLINK_FOLLOW) != 0) {
        const std::string reason = Reason();
        named_.clear();
        throw Error("cannot write " + final_path_ + ": " + reason);
      }
    }
    if (::close(fd_) != 0) {
      fd_ = -1;
      throw Error("cannot write " + final_path_ + ": " + Reason());
    }
    fd_ = -1;
    if (::rename(named_.c_str(), final_path_.c_str()) != 0)
      throw Error("cannot rename " + named_ + " to " + final_path_ + ": " + Reason());
    named_.clear();
  }

 private:
  std::string final_path_;
  std::string named_;  // the temporary name, "" while unnamed or once renamed
  int fd_ = -1;
};

// Makes the renames in `dir` durable.
void SyncFolder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string ParentOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// What holds the lock: the PID the holder wrote into the lock file.
std::string HolderOf(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {  // the holder may not have written it yet
    char buf[32] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    if (n > 0) {
      std::string pid(buf, static_cast<std::size_t>(n));
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      if (!pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos)
        return "PID " + pid;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "a process that did not say its PID";
}

}  // namespace

void WriteAll(int fd, const std::string& data, const std::string& name) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error("cannot write " + name + ": " + Reason());
    }
    done += static_cast<std::size_t>(n);
  }
}

void CheckOutputFile(const std::string& path, bool folder_must_exist) {
  if (path.empty()) throw OutputError("output file: expected a file name, got an empty one");
  if (const std::string kind = NonRegularKind(path); !kind.empty())
    throw OutputError("output file " + path + ": it is " + kind +
                      "; expected a regular file (replaced) or a name that does not exist yet");
  const std::string parent = ParentOf(path);
  std::error_code ec;
  const fs::file_status st = fs::status(parent, ec);
  if (!fs::exists(st)) {
    if (!folder_must_exist) return;
    throw OutputError("output file " + path + ": its folder " + parent + " does not exist");
  }
  if (!fs::is_directory(st))
    throw OutputError("output file " + path + ": " + parent + " is not a folder");
}

void CheckOutputFolderPath(const std::string& path) {
  if (path.empty()) throw OutputError("output folder: expected a folder name, got an empty one");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st) || fs::is_directory(st)) return;
  const std::string kind = NonRegularKind(path);
  throw OutputError("output folder " + path + ": not a folder (it is " + (kind.empty() ? "a file" : kind) +
                    "); expected a folder or a name that does not exist yet");
}

void MakeOutputFolder(const std::string& path) {
  CheckOutputFolderPath(path);
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw OutputError("cannot create output folder " + path + ": " + ec.message());
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  if (const std::string kind = NonRegularKind(path); !kind.empty())
    throw OutputError("cannot write " + path + ": it is " + kind +
                      "; expected a regular file (replaced) or a name that does not exist yet");
  TemporaryFile file(ParentOf(path), path);
  file.Write(content);
  file.Commit();
  SyncFolder(ParentOf(path));
}

OutputFolder::OutputFolder(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) throw OutputError("output folder: expected a folder name, got an empty one");
  std::error_code ec;
  const fs::file_status st = fs::status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw OutputError("output folder " + dir_ + ": not a folder");
  fs::create_directories(dir_, ec);
  if (ec) throw OutputError("cannot create output folder " + dir_ + ": " + ec.message());
  const std::string lock_path = dir_ + "/" + kLockFileName;
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw OutputError("cannot write into output folder " + dir_ + ": " + Reason());
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string reason = errno == EWOULDBLOCK ? "" : Reason();
    const std::string holder = reason.empty() ? HolderOf(lock_fd_) : "";
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputError(reason.empty() ? "output folder " + dir_ + " is in use by another gig run (" +
                                           holder + "); wait for it to end or choose another -o"
                                     : "cannot lock output folder " + dir_ + ": " + reason);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) !=
                                           static_cast<ssize_t>(pid.size())) {
    const std::string reason = Reason();
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputError("cannot write into output folder " + dir_ + ": " + reason);
  }
  // A folder where files can be made (the lock file may be older than a
  // change to read-only).
  try {
    TemporaryFile probe(dir_, dir_ + "/run.json");
  } catch (const Error& e) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputError(std::string("output folder ") + dir_ + ": " + e.what());
  }
  RemoveStaleTemporaries();
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

void OutputFolder::RemoveStaleTemporaries() const {
  // Only this process writes here now (it holds the lock): any temporary
  // file is a killed run's.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    for (const char* prefix : {"run.json.tmp", "steps.csv.tmp"})
      if (name.rfind(prefix, 0) == 0) fs::remove(entry.path(), ec);
  }
}

namespace {

// The text of `result` with `record` added as its last key "steps_csv", as
// dump(1) writes the pair, made without a copy of `result` (a finite game's
// run holds every equilibrium in it): the record's lines, one level deeper,
// go before the closing brace.
std::string RunJsonText(const Json& result, const Json& record) {
  if (!result.is_object() || result.empty() || result.contains("steps_csv")) {
    Json copy = result;
    copy["steps_csv"] = record;
    return copy.dump(1) + "\n";
  }
  std::string text = result.dump(1);  // "{\n ...\n}"
  std::string nested;
  for (const char c : record.dump(1)) {
    nested += c;
    if (c == '\n') nested += ' ';
  }
  text.insert(text.size() - 2, ",\n \"steps_csv\": " + nested);
  return text + "\n";
}

}  // namespace

void OutputFolder::Publish(const Json& result, const std::string& csv) const {
  const std::string text = RunJsonText(result, StepsTableRecord(csv));
  TemporaryFile steps(dir_, dir_ + "/" + kStepsTableName);
  steps.Write(csv);
  TemporaryFile run(dir_, dir_ + "/run.json");
  run.Write(text);
  steps.Commit();
  run.Commit();  // last: from here on the folder holds the new pair
  SyncFolder(dir_);
}

}  // namespace gig
