#pragma once
// Failed Device Portal logins slow the next attempts down without holding a worker: an attempt
// inside its back-off window is answered at once (429 with Retry-After) and its password is not
// checked. Windows grow with failures, per address (up to maxAddressSeconds) and per user (up
// to maxUserSeconds, kept short so that an attacker rotating addresses cannot lock the owner
// out for long). Nothing is permanent: failures are forgotten after a quiet quarter of an hour.

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace plumb::service {

class LoginThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  struct Limits {
    int freeFailures = 3;       ///< Failures (per address, per user) before any wait.
    double firstSeconds = 0.5;  ///< The first wait; each further failure doubles it.
    double maxAddressSeconds = 8;
    double maxUserSeconds = 2;
  };

  explicit LoginThrottle(Limits limits) : limits_(limits) {}

  /// Seconds until `address` may try `user` again; 0 when it may now.
  double waitSeconds(const std::string& address, const std::string& user, Clock::time_point now);
  void failed(const std::string& address, const std::string& user, Clock::time_point now);
  /// A login that succeeded: that address starts afresh (the user's record decays on its own).
  void succeeded(const std::string& address);

 private:
  struct Record {
    int failures = 0;
    Clock::time_point until{}, last{};
  };
  void count(Record& r, double capSeconds, Clock::time_point now) const;
  static void forgetQuiet(std::map<std::string, Record>& records, Clock::time_point now);

  Limits limits_;
  std::mutex mutex_;
  std::map<std::string, Record> byAddress_, byUser_;
};

}  // namespace plumb::service
