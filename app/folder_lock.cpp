#include "app/folder_lock.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <string>

#include "sim/config_yaml.h"
#include "sim/message_text.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace battswarm {

namespace fs = std::filesystem;

namespace {

// What the holder wrote into the lock file, on one line: "battswarm VERB (pid P on HOST since T)".
std::string holder_of(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "another battswarm";
  std::string s(buf, static_cast<size_t>(n));
  if (const size_t nl = s.find('\n'); nl != std::string::npos) s.resize(nl);
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return s;
}

}  // namespace

FolderLock::FolderLock(const fs::path& dir, const std::string& verb) {
  const fs::path file = dir / kFileName;
  const auto refuse = [&](const std::string& what) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw LockRefused(path_text(file.string()) + ": " + what +
                      ", not battswarm's lock file; it is left as it is (remove it yourself, or give another folder)");
  };
  // never through a link, never a FIFO's open that blocks: the lock file is written, and a link would
  // make that write land in the user's file it points to
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd_ < 0 && errno == ELOOP) refuse("a symbolic link");
  if (fd_ < 0) throw std::runtime_error("cannot lock " + dir.string() + ": " + file.string() + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot lock " + dir.string() + ": " + file.string() + ": " + std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) refuse("not a regular file");
  if (st.st_nlink != 1) refuse("a hard link to another file");  // truncating it would empty the other name too
  int rc;
  do rc = ::flock(fd_, LOCK_EX | LOCK_NB);
  while (rc != 0 && errno == EINTR);
  if (rc != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? holder_of(fd_) : "";
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw FolderBusy(dir.string() + " is being written by " + holder +
                       "; wait for it to end or stop it, then run this again");
    throw std::runtime_error("cannot lock " + dir.string() + ": " + file.string() + ": " + std::strerror(err));
  }
  // a lock file holds nothing (released) or its holder's line; anything else is a user's file
  {
    char head[10] = {};
    const ssize_t n = ::pread(fd_, head, sizeof head, 0);
    if (n > 0 && (n < ssize_t(sizeof head) || std::memcmp(head, "battswarm ", sizeof head) != 0))
      refuse("a file holding other text");
  }
  // who holds it, for the message a second writer gets (best effort: the lock itself is the flock)
  const std::string who = lock_holder_line(verb);
  if (::ftruncate(fd_, 0) == 0) [[maybe_unused]] ssize_t n = ::pwrite(fd_, who.data(), who.size(), 0);
}

std::string lock_holder_line(const std::string& verb) {
  char host[256] = "unknown host";
  ::gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  char since[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  std::strftime(since, sizeof since, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return "battswarm " + verb + " (pid " + std::to_string(::getpid()) + " on " + host + " since " + since + ")\n";
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  // the holder's name goes with its lock, so that a finished folder holds the same bytes whoever wrote it
  [[maybe_unused]] const int rc = ::ftruncate(fd_, 0);
  ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace battswarm
