// Interruptions (docs/usage.md, "Interruptions"): on SIGINT, SIGTERM or
// SIGHUP the command removes the partial output it owns and exits with
// 128 + the signal number.
//
// The signals are blocked in every thread and taken by one thread of their
// own (sigwait), which may then do ordinary work: remove folders, unlink
// files. The paths to remove are registered here; registration, the creation
// of a partial and its commit hold one mutex, so the cleanup never races a
// commit: a signal that arrives during a commit is served after it, and the
// output is then whole.
//
// Under mpirun a rank also ends on a SIGCONT from its parent while it was
// running (end_on_parents_continue): OpenMPI's mpirun, ending a job, sends
// each rank SIGCONT, waits a second, and only then sends SIGTERM
// (docs/usage.md, "Studies on a cluster").
#pragma once

#include <mutex>
#include <string>

namespace nlcwfs::app {

// Block the signals and start the thread; first thing in main, before any
// other thread exists (threads inherit the mask).
void install_interrupt_handling();

// From now on (on = true) a SIGCONT sent by the parent process while this
// one was not stopped ends it as SIGTERM does (exit 143); until called again
// with false. A SIGCONT that resumes a stopped process is a resume, as
// before: a clock thread ticking every few milliseconds tells the two apart
// (a stopped process's clock thread stops too, so its last tick is old when
// the SIGCONT is read, or it sees the gap first).
void end_on_parents_continue(bool on);

// Held while a partial is created, registered, committed or forgotten.
std::unique_lock<std::recursive_mutex> output_guard();

enum class PartialKind { tree, file, empty_folder };

// With output_guard() held: `path` is this process's to remove on a signal
// (tree: remove_all; file: unlink; empty_folder: rmdir, if still empty).
void own_partial(const std::string& path, PartialKind kind);
// With output_guard() held: no longer ours to remove.
void forget_partial(const std::string& path);

}  // namespace nlcwfs::app
