#pragma once
// Timers and resource measurement for heed bench: wall and thread CPU time, the median of
// repetitions, peak memory, and the machine's name for the report.
#include <chrono>
#include <string>
#include <vector>

namespace heed::cli {

using Clock = std::chrono::steady_clock;

/// CPU time of the calling thread, in seconds.
double thread_cpu_seconds();
/// Wall-clock seconds since t0.
double seconds_since(Clock::time_point t0);
/// The median (the mean of the two middle values for an even count); 0 for none.
double median(std::vector<double> values);
/// Peak resident memory of this process so far, in MiB.
double peak_rss_mib();
/// The CPU's model name (/proc/cpuinfo), else the machine type, else "unknown".
std::string cpu_model();

}  // namespace heed::cli
