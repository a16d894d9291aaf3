// docksim CLI — a command stopped by SIGINT or SIGTERM leaves nothing half-written: the
// temporaries it has open (docksim/temp_files.h: AtomicFile's, a run directory being staged, a
// PNG or a video being encoded) are removed, finished files stay as they were, and the process
// exits with 128 + the signal's number. For every command but train and sweep, which stop
// cleanly on their own (a checkpoint; the cells' processes).
//
// How: the two signals are blocked in the main thread before any other thread starts (threads
// inherit the mask), and one watcher thread waits for them with sigwait() — so the removal runs
// as ordinary code, not in a signal handler, under the registry's lock, which every rename into
// place also takes.
#pragma once

namespace docksim::cli {

// Call once, at the start of main's command dispatch, before any thread is created.
void remove_temporaries_when_stopped();

}  // namespace docksim::cli
