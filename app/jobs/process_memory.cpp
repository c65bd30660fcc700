#include "app/jobs/process_memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace dk {

ProcessMemory processMemory() {
  ProcessMemory memory;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    double kib = 0;
    if (!(fields >> key >> kib)) continue;
    if (key == "VmRSS:") memory.resident_mib = kib / 1024.0;
    if (key == "VmHWM:") memory.peak_mib = kib / 1024.0;
  }
  return memory;
}

}  // namespace dk
