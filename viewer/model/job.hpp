// Background work that ends in a Run: a solve or a trace load. One object, two drivers:
// natively a worker thread calls step() until it returns false; on the web (no threads) the
// app calls step() in time slices each frame. Only step() runs off the UI thread; the UI
// reads progress() (a locked snapshot) and takes the Run once the job is finished.
#pragma once

#include "model/run.hpp"

#include "weecbs/stats.hpp"

#include <memory>
#include <string>

namespace weecbs::viewer {

struct BreakHit;

enum class JobKind { Solve, Load };

struct JobProgress {
  double elapsed = 0;    // seconds
  Stats stats;           // the solver's counters so far (solves)
  int64_t nodes = 0;     // CT nodes recorded so far
  int64_t pops = 0;      // low-level pops recorded so far
  std::string phase;     // "loading", "solving", ...
  double fraction = -1;  // share done when known (trace loads), else -1
};

class Job {
 public:
  virtual ~Job() = default;
  virtual bool step() = 0;                   // one unit of work; false once finished
  virtual void cancel() = 0;                 // any thread; the job ends soon after
  virtual JobProgress progress() const = 0;  // any thread
  virtual std::string title() const = 0;
  // After step() returned false: the run, or null with error() saying why.
  virtual std::unique_ptr<Run> take_run() = 0;
  virtual std::string error() const = 0;
  virtual JobKind kind() const = 0;
  // A trace load's reading time in seconds once finished (the status line), 0 for solves.
  virtual double seconds() const { return 0; }
  // A job stopped at a breakpoint (only solves have them): it waits, not finished, until
  // resume(); pause_hit() says which breakpoint fired (null when not paused) and
  // snapshot_run() copies the model so far (null when the job has none).
  virtual bool paused() const { return false; }
  virtual const BreakHit* pause_hit() const { return nullptr; }
  virtual std::unique_ptr<Run> snapshot_run() const { return nullptr; }
  virtual void resume() {}
};

}  // namespace weecbs::viewer
