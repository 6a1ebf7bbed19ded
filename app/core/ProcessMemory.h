#pragma once
// Peak memory of this process, as the benchmarks and `plumb register --json` report it.

namespace plumb {

/// Peak resident memory of this process so far, MB.
double peakRssMb();

}  // namespace plumb
