#include "frame_stats.hpp"

#include "worker.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <vector>

namespace weecbs::platform {
namespace {

struct Frames {
  std::vector<float> ms;  // since the last reset (capped: an hour at 60 fps)
  double sum = 0, max = 0;
  long long count = 0, over50 = 0, over100 = 0;
};

Frames& frames() {
  static Frames* f = new Frames();
  return *f;
}

double quantile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

void record_frame(double ms) {
  Frames& f = frames();
  if (f.ms.size() < 216000) f.ms.push_back(static_cast<float>(ms));
  f.sum += ms;
  f.max = std::max(f.max, ms);
  ++f.count;
  f.over50 += ms > 50;
  f.over100 += ms > 100;
}

std::string frame_stats_json(bool reset) {
  Frames& f = frames();
  const WorkerStats w = worker_stats();
  const nlohmann::ordered_json j = {{"frames", f.count},
                                    {"mean_ms", f.count ? f.sum / static_cast<double>(f.count) : 0.0},
                                    {"p50_ms", quantile(f.ms, 0.5)},
                                    {"p95_ms", quantile(f.ms, 0.95)},
                                    {"p99_ms", quantile(f.ms, 0.99)},
                                    {"max_ms", f.max},
                                    {"over_50ms", f.over50},
                                    {"over_100ms", f.over100},
                                    {"steps", w.steps},
                                    {"max_step_ms", w.max_step_ms},
                                    {"max_pump_ms", w.max_pump_ms}};
  if (reset) {
    f = Frames{};
    reset_worker_stats();
  }
  return j.dump();
}

}  // namespace weecbs::platform
