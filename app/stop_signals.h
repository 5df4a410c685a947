// SIGINT, SIGTERM and SIGHUP as a request to stop, polled by the long loops (a run's ticks, a batch's
// workers) so that they end cleanly: temporary folders removed, nothing half-written left.
// The first signal asks; a second one ends at once (the loops poll stop_count() for it); a third
// meets the default action. A signal ignored when the process started stays ignored (a batch
// starts its workers so, and leaves the stopping to itself).
#pragma once

namespace battswarm {

// Installs the handlers (again after a fork is harmless), and ignores SIGPIPE: a closed output
// pipe makes writes fail rather than end the process before it cleans up.
void install_stop_handlers();
// A batch also stops on SIGUSR1, which its Slurm script asks for shortly before the time limit
// (--signal=B:USR1@grace): a stop that merge can tell from a user's scancel (SIGTERM).
void install_time_limit_handler();
// In a batch's forked worker, before it runs: SIGINT and SIGHUP ignored (a Ctrl-C or a hangup
// reaches the whole process group, and the batch decides), SIGTERM default until the run installs its handler,
// and no signal counted yet.
void reset_stop_signals_for_worker();
// The first stop signal received (SIGINT, SIGTERM or SIGHUP), or 0.
int stop_signal();
// How many stop signals arrived so far.
int stop_count();
// "SIGINT", "SIGTERM", ...
const char* signal_name(int sig);
// Exit code of a process stopped by sig: 128 + sig, as the shell reports it.
inline int stopped_exit_code(int sig) { return 128 + sig; }

}  // namespace battswarm
