#include "headset/common/UtcTime.h"

namespace plumb {

std::string utcNowFormatted(const char* format) {
  return utcFormatted(std::time(nullptr), format);
}

std::string utcFormatted(std::time_t seconds, const char* format) {
  std::tm utc{};
#if defined(_WIN32)
  gmtime_s(&utc, &seconds);
#else
  gmtime_r(&seconds, &utc);
#endif
  char text[64];
  const std::size_t n = std::strftime(text, sizeof text, format, &utc);
  return std::string(text, n);
}

}  // namespace plumb
