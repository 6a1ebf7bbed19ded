// The failed-login back-off, on a clock of the test's: windows per address and per user that
// double and stop at their caps, an owner never locked out for longer than the user's cap even
// by an attacker rotating addresses, and nothing kept for ever.

#include "service/LoginThrottle.h"

#include <gtest/gtest.h>

namespace plumb::service {
namespace {

using Clock = LoginThrottle::Clock;
using std::chrono::milliseconds;

TEST(LoginThrottle, WindowsDoubleFromTheThirdFailureAndStopAtTheirCaps) {
  LoginThrottle throttle({3, 0.5, 8, 2});
  Clock::time_point now{};
  EXPECT_EQ(throttle.waitSeconds("10.0.0.9", "coordinator", now), 0);
  std::vector<double> waits;
  for (int failure = 1; failure <= 9; ++failure) {
    throttle.failed("10.0.0.9", "coordinator", now);
    waits.push_back(throttle.waitSeconds("10.0.0.9", "someone", now));  // the address's own
    now += std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(waits.back() + 0.001));
  }
  EXPECT_EQ(waits, (std::vector<double>{0, 0, 0.5, 1, 2, 4, 8, 8, 8}));
  throttle.succeeded("10.0.0.9");
  EXPECT_EQ(throttle.waitSeconds("10.0.0.9", "someone", now), 0);
}

TEST(LoginThrottle, AnAttackerRotatingAddressesCannotLockTheOwnerOutForLong) {
  LoginThrottle throttle({3, 0.5, 8, 2});
  Clock::time_point now{};
  for (int k = 0; k < 200; ++k) {
    const std::string address = "127.0." + std::to_string(k / 250) + "." + std::to_string(k % 250);
    if (throttle.waitSeconds(address, "coordinator", now) == 0)
      throttle.failed(address, "coordinator", now);
    now += milliseconds(2);
  }
  const double owner = throttle.waitSeconds("192.168.1.20", "coordinator", now);
  EXPECT_GT(owner, 0);  // the user's window holds everyone back a little,
  EXPECT_LE(owner, 2);  // but never longer than its cap
  EXPECT_EQ(throttle.waitSeconds("192.168.1.20", "coordinator", now + milliseconds(2001)), 0);
}

TEST(LoginThrottle, FailuresAreForgottenAfterAQuietQuarterOfAnHour) {
  LoginThrottle throttle({3, 0.5, 8, 2});
  Clock::time_point now{};
  for (int i = 0; i < 6; ++i) throttle.failed("10.0.0.9", "coordinator", now);
  EXPECT_GT(throttle.waitSeconds("10.0.0.9", "coordinator", now), 0);
  now += std::chrono::minutes(16);
  EXPECT_EQ(throttle.waitSeconds("10.0.0.9", "coordinator", now), 0);
  throttle.failed("10.0.0.9", "coordinator", now);  // counting starts again from one
  EXPECT_EQ(throttle.waitSeconds("10.0.0.9", "coordinator", now), 0);
}

}  // namespace
}  // namespace plumb::service
