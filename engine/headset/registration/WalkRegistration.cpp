#include "headset/registration/WalkRegistration.h"

#include <algorithm>

#include "headset/registration/WalkTracker.h"

namespace plumb {

std::optional<Eigen::Matrix4d> WalkRegistration::live(std::size_t frame) const {
  if (frame >= hasLivePose.size() || !hasLivePose[frame]) return std::nullopt;
  return livePoses[frame];
}

std::optional<Eigen::Matrix4d> WalkRegistration::review(std::size_t frame) const {
  if (frame >= odometry.walkedM.size()) return std::nullopt;
  const std::size_t stretch = odometry.sinceBreak(frame);
  std::size_t end = odometry.walkedM.size();
  for (const TrackingBreak& b : odometry.breaks)
    if (b.frame > frame) end = std::min(end, b.frame);
  std::vector<DriftSample> samples;
  for (const WalkAttempt& a : attempts)
    if (a.accepted && a.frame >= stretch && a.frame < end)
      samples.push_back({a.anchorWalkedM, a.T_bim_from_world});
  if (samples.empty()) return std::nullopt;
  return driftTrendAt(samples, odometry.walkedM[frame], odometry.heads[frame], false, trend);
}

std::size_t WalkRegistration::accepted() const {
  return std::size_t(std::count_if(attempts.begin(), attempts.end(),
                                   [](const WalkAttempt& a) { return a.accepted; }));
}

WalkRegistration registerWalk(const RecordingReader& reader, const RegistrationModel& model,
                              const RegistrationOptions& options, const WalkTrackingOptions& walk,
                              const FusionOptions& fusion, const Progress& progress) {
  const std::size_t n = reader.frameCount();
  if (n == 0) return {};
  // The recording is there to read again: the tracker reads a window's frames when it fuses
  // them, and knows the recording's frame rate from the start.
  WalkTracker tracker(model, options, walk, fusion, reader.lut(), reader.rig2cam(),
                      medianFrameInterval(reader),
                      [&reader](std::size_t f) { return reader.frame(f); });
  for (std::size_t f = 0; f < n; ++f) {
    progress.update("registering the walk", double(f) / double(n));
    tracker.addPose(reader.timestamp(f), reader.rig2world(f));
  }
  return tracker.finish();
}

}  // namespace plumb
