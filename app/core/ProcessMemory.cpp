#include "core/ProcessMemory.h"

#include <fstream>
#include <string>

namespace plumb {

double peakRssMb() {
  // VmHWM belongs to this program's own address space. getrusage's ru_maxrss does not: after
  // fork and exec it keeps the parent's resident size, so a child started by a large benchmark
  // would report the benchmark's memory.
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kilobytes = 0;
      status >> kilobytes;
      return kilobytes / 1024.0;
    }
    status.ignore(4096, '\n');
  }
  return 0;
}

}  // namespace plumb
