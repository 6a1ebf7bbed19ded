#pragma once
// The one way Plumb writes the current time: UTC, formatted as strftime does.

#include <ctime>
#include <string>

namespace plumb {

/// `seconds` (since 1970) in UTC, e.g. with "%Y-%m-%dT%H:%M:%SZ": "2026-12-16T22:25:01Z".
std::string utcFormatted(std::time_t seconds, const char* format);
/// Now, the same way.
std::string utcNowFormatted(const char* format);

}  // namespace plumb
