#include "core/process_memory.h"

#include <cstdio>
#include <cstring>

namespace kw {

ProcessMemory read_process_memory() {
  ProcessMemory m;
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return m;
  char line[256];
  while (std::fgets(line, sizeof line, f)) {
    // lines like "VmRSS:\t  123456 kB"
    if (std::strncmp(line, "VmRSS:", 6) == 0) std::sscanf(line + 6, "%ld", &m.rss_kb);
    if (std::strncmp(line, "VmHWM:", 6) == 0) std::sscanf(line + 6, "%ld", &m.peak_rss_kb);
  }
  std::fclose(f);
  return m;
}

}  // namespace kw
