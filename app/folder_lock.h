// An advisory lock on a folder this program writes (a batch folder, a merge's output): flock(2) on
// DIR/.battswarm.lock, held for the lock object's life. A second writer is refused with the
// holder's verb, pid and host. The kernel drops the lock when its holder dies, so a killed batch
// never blocks its resume; on NFS, Linux maps flock to fcntl byte-range locks.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/config_yaml.h"

namespace battswarm {

// Another process holds the folder: bad timing, not bad input (exit 1 by convention).
struct FolderBusy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// DIR/.battswarm.lock is something this program never wrote (a symbolic link, not a regular file, a
// hard link, a file holding other text): bad input, exit 2; the file is left untouched.
struct LockRefused : ConfigError {
  using ConfigError::ConfigError;
};

// "battswarm VERB (pid P on HOST since T)\n": what a lock's holder writes into its lock file, for
// the message a second writer gets.
std::string lock_holder_line(const std::string& verb);

class FolderLock {
 public:
  static constexpr const char* kFileName = ".battswarm.lock";

  // Locks `dir` (which must exist) for `verb`. Throws FolderBusy ("DIR is being written by
  // battswarm VERB (pid P on HOST since T); ..."), LockRefused, or std::runtime_error naming the
  // lock file.
  FolderLock(const std::filesystem::path& dir, const std::string& verb);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace battswarm
