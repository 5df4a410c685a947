// Waiting for batch workers: returns as soon as one of them exits (or after a timeout), so that a
// finished run's slot is refilled at once instead of at the next 100 ms poll. Over a study of
// 13,000 short runs on 2 workers the poll alone left about 5 minutes of idle slots.
#pragma once

#include <chrono>
#include <vector>

#include <sys/types.h>

namespace battswarm {

// Blocks until one of `pids` has exited (its exit not yet reaped) or `timeout` has passed,
// whichever is first. Reaps nothing; without pidfd support it just sleeps the timeout.
void wait_for_worker_exit(const std::vector<pid_t>& pids, std::chrono::milliseconds timeout);

}  // namespace battswarm
