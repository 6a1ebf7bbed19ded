#include "service/LoginThrottle.h"

#include <algorithm>
#include <cmath>

namespace plumb::service {
namespace {

constexpr auto kForgetAfter = std::chrono::minutes(15);
constexpr std::size_t kMostRecords = 4096;  // rotating addresses cannot grow the map further

double secondsUntil(LoginThrottle::Clock::time_point until, LoginThrottle::Clock::time_point now) {
  return until > now ? std::chrono::duration<double>(until - now).count() : 0.0;
}

}  // namespace

double LoginThrottle::waitSeconds(const std::string& address, const std::string& user,
                                  Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  double wait = 0;
  if (const auto a = byAddress_.find(address); a != byAddress_.end())
    wait = std::max(wait, secondsUntil(a->second.until, now));
  if (const auto u = byUser_.find(user); u != byUser_.end())
    wait = std::max(wait, secondsUntil(u->second.until, now));
  return wait;
}

void LoginThrottle::count(Record& r, double capSeconds, Clock::time_point now) const {
  if (now - r.last > kForgetAfter) r.failures = 0;
  r.last = now;
  ++r.failures;
  if (r.failures < limits_.freeFailures) return;
  const double wait = std::min(
      capSeconds, limits_.firstSeconds * std::pow(2.0, double(r.failures - limits_.freeFailures)));
  r.until = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));
}

void LoginThrottle::forgetQuiet(std::map<std::string, Record>& records, Clock::time_point now) {
  if (records.size() < kMostRecords) return;
  for (auto it = records.begin(); it != records.end();)
    it = now - it->second.last > kForgetAfter || it->second.until < now ? records.erase(it)
                                                                        : std::next(it);
  if (records.size() >= kMostRecords) records.clear();  // still full: start afresh, never block
}

void LoginThrottle::failed(const std::string& address, const std::string& user,
                           Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  forgetQuiet(byAddress_, now);
  forgetQuiet(byUser_, now);
  count(byAddress_[address], limits_.maxAddressSeconds, now);
  count(byUser_[user], limits_.maxUserSeconds, now);
}

void LoginThrottle::succeeded(const std::string& address) {
  std::lock_guard<std::mutex> lock(mutex_);
  byAddress_.erase(address);
}

}  // namespace plumb::service
