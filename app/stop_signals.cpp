#include "app/stop_signals.h"

#include <csignal>

namespace battswarm {
namespace {

volatile std::sig_atomic_t g_first = 0;
volatile std::sig_atomic_t g_count = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_first == 0) g_first = sig;
  g_count = g_count + 1;
  if (g_count >= 2) {
    // from now on the default action: a third signal ends the process even if the loop hangs
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigaction(SIGINT, &dfl, nullptr);
    sigaction(SIGTERM, &dfl, nullptr);
    sigaction(SIGHUP, &dfl, nullptr);
    sigaction(SIGUSR1, &dfl, nullptr);
  }
}

void install(int sig) {
  struct sigaction old {};
  sigaction(sig, nullptr, &old);
  if (old.sa_handler == SIG_IGN) return;  // ignored by whoever started us: keep it so
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and the loop looks at the flag
  sigaction(sig, &sa, nullptr);
}

}  // namespace

void install_stop_handlers() {
  install(SIGINT);
  install(SIGTERM);
  install(SIGHUP);  // the terminal went away: stop as cleanly as for SIGTERM
  // a closed pipe on stdout or stderr (`battswarm batch ... | head`) must not kill the work
  // with nothing cleaned up: writes to it fail instead, and the results go on into files
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ign, nullptr);
}

void install_time_limit_handler() { install(SIGUSR1); }

void reset_stop_signals_for_worker() {
  g_first = 0;
  g_count = 0;
  struct sigaction sa {};
  sa.sa_handler = SIG_IGN;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);  // a hangup reaches the whole group too
  sigaction(SIGUSR1, &sa, nullptr);  // the batch's time-limit warning, never a worker's
  sa.sa_handler = SIG_DFL;
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() { return g_first; }
int stop_count() { return g_count; }

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGUSR1: return "SIGUSR1";
    default: return "a signal";
  }
}

}  // namespace battswarm
