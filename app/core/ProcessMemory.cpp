#include "core/ProcessMemory.h"

#include <sys/resource.h>

namespace plumb {

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

}  // namespace plumb
