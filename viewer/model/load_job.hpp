// Loading a trace file: one step (the core reader), off the UI thread natively, with its
// progress (bytes read) and a cancel that stops the reader.
#pragma once

#include "model/job.hpp"

#include "weecbs/trace.hpp"

#include <atomic>
#include <chrono>
#include <string>

namespace weecbs::viewer {

class LoadJob : public Job {
 public:
  explicit LoadJob(std::string path);
  bool step() override;
  void cancel() override { control_.cancel = true; }  // the reader stops within a block
  JobProgress progress() const override;
  std::string title() const override { return "loading " + path_; }
  std::unique_ptr<Run> take_run() override;
  std::string error() const override { return error_; }
  JobKind kind() const override { return JobKind::Load; }
  double seconds() const override { return seconds_; }

 private:
  std::string path_;
  std::unique_ptr<TraceData> data_;
  TraceReadControl control_;
  std::string error_;
  std::atomic<bool> done_{false};
  std::chrono::steady_clock::time_point start_;
  double seconds_ = 0;
};

}  // namespace weecbs::viewer
