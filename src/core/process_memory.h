// The process's own memory use, for the soak (./kw soak) and long runs: resident set size now
// and at its peak, from /proc/self/status (Linux).
#pragma once

namespace kw {

struct ProcessMemory {
  long rss_kb = 0;       // VmRSS: resident now, kB
  long peak_rss_kb = 0;  // VmHWM: the largest resident size so far, kB
};

// zeros where /proc/self/status is not available
ProcessMemory read_process_memory();

}  // namespace kw
