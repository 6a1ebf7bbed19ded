// The one way Plumb writes the time (UtcTime.h): UTC, whatever the machine's time zone.

#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>

#include "headset/common/UtcTime.h"

namespace plumb {
namespace {

TEST(UtcTime, WritesUniversalTimeWhateverTheLocalZone) {
  const char* before = std::getenv("TZ");
  const std::string saved = before ? before : "";
  ::setenv("TZ", "Asia/Kathmandu", 1);  // +05:45: a wrong zone would show in the minutes
  ::tzset();
  EXPECT_EQ(utcFormatted(1797459901, "%Y-%m-%dT%H:%M:%SZ"), "2026-12-16T22:25:01Z");
  EXPECT_EQ(utcFormatted(0, "%Y-%m-%d %H:%M"), "1970-01-01 00:00");
  EXPECT_EQ(utcFormatted(951782400, "%j"), "060");  // 29 February 2000, a leap day
  if (before)
    ::setenv("TZ", saved.c_str(), 1);
  else
    ::unsetenv("TZ");
  ::tzset();
}

TEST(UtcTime, NowIsTheClockReadTheSameWay) {
  const char* format = "%Y-%m-%dT%H:%M:%SZ";
  const std::time_t start = std::time(nullptr);
  const std::string now = utcNowFormatted(format);
  const std::time_t end = std::time(nullptr);
  EXPECT_TRUE(now == utcFormatted(start, format) || now == utcFormatted(end, format)) << now;
}

}  // namespace
}  // namespace plumb
