#include "interrupt.h"

#include <csignal>
#include <cstdio>
#include <thread>

#include <pthread.h>
#include <unistd.h>

#include "docksim/temp_files.h"

namespace docksim::cli {

void remove_temporaries_when_stopped() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;  // keep the default action
  std::thread([set] {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) return;
    std::lock_guard<std::mutex> g(temp_files_lock());  // held until _exit: no rename after this
    const int removed = remove_registered_temps_locked();
    std::fprintf(stderr, "\nstopped by %s: removed %d temporaries; finished files are complete, nothing is "
                 "half-written\n", sig == SIGINT ? "SIGINT" : "SIGTERM", removed);
    std::fflush(stderr);
    ::_exit(128 + sig);
  }).detach();
}

}  // namespace docksim::cli
