#include "app/worker_wait.h"

#include <cerrno>
#include <thread>

#include <poll.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace battswarm {

void wait_for_worker_exit(const std::vector<pid_t>& pids, std::chrono::milliseconds timeout) {
  // a pidfd turns readable when its process exits (Linux >= 5.3)
  std::vector<pollfd> fds;
  for (const pid_t pid : pids) {
    const int fd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
    if (fd >= 0) {
      fds.push_back({fd, POLLIN, 0});
    } else if (errno == ESRCH) {
      return;  // gone already: there is something to reap
    } else {
      for (const pollfd& p : fds) ::close(p.fd);
      std::this_thread::sleep_for(timeout);  // no pidfds here: poll as before
      return;
    }
  }
  if (!fds.empty()) ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));
  else std::this_thread::sleep_for(timeout);
  for (const pollfd& p : fds) ::close(p.fd);
}

}  // namespace battswarm
