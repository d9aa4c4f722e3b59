// Shared pieces of the speed benchmarks: timing contenders side by side and the common command
// line (--points N, --json).
#ifndef PSX_BENCHMARK_SUPPORT_H
#define PSX_BENCHMARK_SUPPORT_H

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace psx_benchmark {

// Best time of each contender over `repeats` rounds, the contenders taking turns within a round:
// on this virtual machine speed drifts by 10-20 % over tens of seconds, and taking turns lets
// every contender meet the same fast and slow phases instead of one getting all the slow ones.
// Each round starts one contender later, because the same program measured 5-10 % slower
// whenever it ran first in every round.
inline std::vector<double> best_seconds_taking_turns(const std::vector<std::function<void()>>& contenders,
                                                     int repeats)
{
  std::vector<double> best(contenders.size(), 1e300);
  for(int r = 0; r < repeats; ++r)
    for(std::size_t turn = 0; turn < contenders.size(); ++turn) {
      const std::size_t c = (turn + std::size_t(r)) % contenders.size();
      const auto start = std::chrono::steady_clock::now();
      contenders[c]();
      best[c] = std::min(best[c], std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  return best;
}

// The RMS distance of points (anything with x(), y(), z()) to the unit sphere at the origin:
// the quality check printed beside the timings of the sphere benchmarks.
template <typename Point>
double rms_to_unit_sphere(const std::vector<Point>& points)
{
  double sum = 0.;
  for(const Point& p : points) {
    const double r = std::sqrt(double(p.x()) * double(p.x()) + double(p.y()) * double(p.y()) + double(p.z()) * double(p.z()));
    sum += (r - 1.) * (r - 1.);
  }
  return std::sqrt(sum / double(points.size()));
}

struct Options
{
  std::size_t points = 1000000;
  bool json = false;
  bool valid = true;
};

// `program [--points N] [--json]`; prints the usage and sets `valid` to false otherwise.
inline Options parse_options(int argc, char** argv, const std::string& program)
{
  Options options;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--points") && i + 1 < argc)
      options.points = std::stoul(argv[++i]);
    else if(!std::strcmp(argv[i], "--json"))
      options.json = true;
    else {
      std::cerr << "usage: " << program << " [--points N] [--json]\n";
      options.valid = false;
      return options;
    }
  }
  return options;
}

} // namespace psx_benchmark

#endif // PSX_BENCHMARK_SUPPORT_H
