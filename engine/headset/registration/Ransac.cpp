#include "headset/registration/Ransac.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "headset/common/WorkCount.h"
#include "headset/registration/Scoring.h"

namespace plumb {
namespace {

constexpr int kBlockIterations = 1024;  ///< Iterations per random stream (thread-count free).
constexpr std::size_t kKeep = 8;        ///< Top hypotheses kept per block.
constexpr int kYawBins = 36;            ///< The best hypothesis per 10-degree yaw bin is kept too,
                                        ///< so that a symmetric alternative survives.
constexpr float kPi = 3.14159265358979f;

float wrapAngle(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

/// Keeps the best `kKeep` hypotheses, best first, ties by insertion order.
void keepTop(std::vector<RansacHypothesis>& top, const RansacHypothesis& h) {
  if (top.size() == kKeep && top.back().inliers >= h.inliers) return;
  auto at = std::upper_bound(top.begin(), top.end(), h,
                             [](const auto& x, const auto& y) { return x.inliers > y.inliers; });
  top.insert(at, h);
  if (top.size() > kKeep) top.pop_back();
}

constexpr std::size_t kScoreBlock = 64;  ///< Correspondences scored between rejection checks.

/// Correspondence pairs (scan point, model point) as one array per coordinate.
struct ScoringPairs {
  explicit ScoringPairs(std::size_t size)
      : sx(size, 0.0f),
        sy(size, 0.0f),
        sz(size, 0.0f),
        tx(size, 1e6f),
        ty(size, 1e6f),
        tz(size, 1e6f) {}
  Vec3f source(std::size_t k) const { return {sx[k], sy[k], sz[k]}; }
  Vec3f target(std::size_t k) const { return {tx[k], ty[k], tz[k]}; }
  void set(std::size_t k, const Vec3f& source, const Vec3f& target) {
    sx[k] = source.x(), sy[k] = source.y(), sz[k] = source.z();
    tx[k] = target.x(), ty[k] = target.y(), tz[k] = target.z();
  }
  /// Pairs from `from` to from + kScoreBlock that the yaw pose (cos c, sin s, translation t)
  /// brings within sqrt(d2) of each other.
  std::uint32_t inliersOf(std::size_t from, float c, float s, const Vec3f& t, float d2) const {
    std::uint32_t count = 0;
    for (std::size_t k = from; k < from + kScoreBlock; ++k) {
      const float x = c * sx[k] - s * sy[k] + t.x() - tx[k];
      const float y = s * sx[k] + c * sy[k] + t.y() - ty[k];
      const float z = sz[k] + t.z() - tz[k];
      count += x * x + y * y + z * z < d2 ? 1u : 0u;
    }
    return count;
  }
  std::vector<float> sx, sy, sz, tx, ty, tz;
};

struct Block {
  std::vector<RansacHypothesis> top;
  std::vector<RansacHypothesis> perYaw = std::vector<RansacHypothesis>(kYawBins);
  std::uint64_t scored = 0;
};

int yawBin(float yaw) {
  const float wrapped = wrapAngle(yaw) + kPi;  // 0 .. 2 pi
  return std::min(kYawBins - 1, int(wrapped / (2 * kPi) * kYawBins));
}

}  // namespace

bool distinctPoses(const YawPose& a, const YawPose& b, const PoseSeparation& separation,
                   const Vec3f& at) {
  return (a.apply(at) - b.apply(at)).norm() > separation.translationM ||
         std::fabs(wrapAngle(a.yawRad - b.yawRad)) > separation.rotationRad;
}

YawPose yawPoseOf(const Eigen::Matrix4f& m) {
  YawPose p;
  p.yawRad = std::atan2(m(1, 0), m(0, 0));
  p.translation = m.topRightCorner<3, 1>();
  return p;
}

Eigen::Matrix4f YawPose::matrix() const {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisf(yawRad, Vec3f::UnitZ()).toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Vec3f YawPose::apply(const Vec3f& p) const {
  const float c = std::cos(yawRad), s = std::sin(yawRad);
  return Vec3f(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()) + translation;
}

RansacResult ransacYaw(const std::vector<Vec3f>& sourcePoints,
                       const std::vector<Vec3f>& sourceNormals,
                       const std::vector<Vec3f>& targetPoints,
                       const std::vector<Vec3f>& targetNormals,
                       const std::vector<Correspondence>& correspondences,
                       const RansacOptions& options) {
  RansacResult result;
  const std::size_t n = correspondences.size();
  if (n < 2 || options.iterations <= 0) return result;
  // Correspondences in a fixed shuffled order.
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  std::mt19937_64 shuffle(options.seed ^ 0x9E3779B97F4A7C15ull);
  std::shuffle(order.begin(), order.end(), shuffle);
  // One array per coordinate, padded to whole blocks with pairs that are never inliers, for
  // the scoring loop to run on vector registers.
  const std::size_t padded = (n + kScoreBlock - 1) / kScoreBlock * kScoreBlock;
  ScoringPairs pairs(padded);
  for (std::size_t k = 0; k < n; ++k)
    pairs.set(k, sourcePoints[correspondences[order[k]].source],
              targetPoints[correspondences[order[k]].target]);
  const float d2 = options.inlierDistanceM * options.inlierDistanceM;
  const float minHorizontal2 = 4 * options.inlierDistanceM * options.inlierDistanceM;
  const float ratio2 = options.edgeLengthRatio * options.edgeLengthRatio;
  const int blocks = (options.iterations + kBlockIterations - 1) / kBlockIterations;
  std::vector<Block> results(static_cast<std::size_t>(blocks));

  tbb::parallel_for(tbb::blocked_range<int>(0, blocks, 1), [&](const auto& range) {
    for (int b = range.begin(); b != range.end(); ++b) {
      Block& block = results[std::size_t(b)];
      std::mt19937_64 rng(options.seed * 0x100000001B3ull +
                          std::uint64_t(b) * 0x9E3779B97F4A7C15ull);
      std::uniform_int_distribution<std::size_t> pick(0, n - 1);
      const int count = std::min(kBlockIterations, options.iterations - b * kBlockIterations);
      for (int it = 0; it < count; ++it) {
        const std::size_t i = pick(rng), j = pick(rng);
        if (i == j) continue;
        const Vec3f si = pairs.source(i), sj = pairs.source(j);
        const Vec3f ti = pairs.target(i), tj = pairs.target(j);
        const Vec3f ds = sj - si, dt = tj - ti;
        // Checks before solving: the pair must look the same in both clouds.
        if (std::fabs(ds.z() - dt.z()) > options.inlierDistanceM) continue;
        // Squared lengths: no square root for the samples the checks reject.
        const float ls2 = ds.squaredNorm(), lt2 = dt.squaredNorm();
        if (ls2 < ratio2 * lt2 || lt2 < ratio2 * ls2) continue;
        const float hs2 = ds.x() * ds.x() + ds.y() * ds.y();
        const float ht2 = dt.x() * dt.x() + dt.y() * dt.y();
        if (hs2 < minHorizontal2 || ht2 < minHorizontal2) continue;
        // The rotation turning ds onto dt about the vertical, from their dot and cross
        // products: no trigonometry until the normals agree.
        const float scale = 1.0f / std::sqrt(hs2 * ht2);
        const float c = (ds.x() * dt.x() + ds.y() * dt.y()) * scale;
        const float s = (ds.x() * dt.y() - ds.y() * dt.x()) * scale;
        const auto rotate = [c, s](const Vec3f& p) {
          return Vec3f(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
        };
        const std::uint32_t ci = order[i], cj = order[j];
        if (rotate(sourceNormals[correspondences[ci].source])
                    .dot(targetNormals[correspondences[ci].target]) < options.normalAgreementCos ||
            rotate(sourceNormals[correspondences[cj].source])
                    .dot(targetNormals[correspondences[cj].target]) < options.normalAgreementCos)
          continue;
        YawPose pose;
        pose.yawRad = std::atan2(s, c);
        pose.translation = 0.5f * (ti + tj) - rotate(0.5f * (si + sj));
        ++block.scored;
        // Score with early rejection: stop once the remaining correspondences cannot lift
        // this hypothesis past the weakest one kept.
        RansacHypothesis& bin = block.perYaw[std::size_t(yawBin(pose.yawRad))];
        const std::uint32_t topBar =
            block.top.size() == kKeep ? block.top.back().inliers : std::uint32_t(0);
        const std::uint32_t bar = std::min(topBar, bin.inliers);
        std::uint32_t inliers = 0;
        bool rejected = false;
        for (std::size_t from = 0; from < padded && !rejected; from += kScoreBlock) {
          inliers += pairs.inliersOf(from, c, s, pose.translation, d2);
          const std::size_t to = std::min(n, from + kScoreBlock);
          rejected = to < n && inliers + (n - to) <= bar;
        }
        if (rejected) continue;
        if (inliers > bin.inliers) bin = {pose, inliers};
        if (inliers <= topBar) continue;
        keepTop(block.top, {pose, inliers});
      }
    }
  });

  std::vector<RansacHypothesis> all;
  for (const Block& b : results) {
    result.hypothesesScored += b.scored;
    countWork(Work::Hypotheses, b.scored);
    all.insert(all.end(), b.top.begin(), b.top.end());
    for (const RansacHypothesis& h : b.perYaw)
      if (h.inliers > 0) all.push_back(h);
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& x, const auto& y) { return x.inliers > y.inliers; });
  if (all.empty()) return result;
  result.best = all.front();
  for (std::size_t k = 1; k < all.size(); ++k) {
    if (distinctPoses(all[k].pose, result.best.pose, options.distinct, options.headset)) {
      result.runnerUp = all[k];
      break;
    }
  }
  result.ranked = std::move(all);
  return result;
}

YawPose refineYawPose(const std::vector<Vec3f>& sourcePoints,
                      const std::vector<Vec3f>& targetPoints,
                      const std::vector<Correspondence>& correspondences, const YawPose& pose,
                      float distanceM) {
  const float d2 = distanceM * distanceM;
  Eigen::Vector3d sumS = Eigen::Vector3d::Zero(), sumT = Eigen::Vector3d::Zero();
  std::vector<std::pair<Vec3f, Vec3f>> inliers;
  for (const Correspondence& c : correspondences) {
    const Vec3f& s = sourcePoints[c.source];
    const Vec3f& t = targetPoints[c.target];
    if ((pose.apply(s) - t).squaredNorm() >= d2) continue;
    inliers.emplace_back(s, t);
    sumS += s.cast<double>();
    sumT += t.cast<double>();
  }
  if (inliers.size() < 3) return pose;
  const Eigen::Vector3d ms = sumS / double(inliers.size()), mt = sumT / double(inliers.size());
  double sinSum = 0, cosSum = 0;
  for (const auto& [s, t] : inliers) {
    const Eigen::Vector3d a = s.cast<double>() - ms, b = t.cast<double>() - mt;
    cosSum += a.x() * b.x() + a.y() * b.y();
    sinSum += a.x() * b.y() - a.y() * b.x();
  }
  YawPose out;
  out.yawRad = float(std::atan2(sinSum, cosSum));
  const float c = std::cos(out.yawRad), s = std::sin(out.yawRad);
  const Vec3f msf = ms.cast<float>();
  out.translation =
      mt.cast<float>() - Vec3f(c * msf.x() - s * msf.y(), s * msf.x() + c * msf.y(), msf.z());
  return out;
}

VerifiedPoses verifyHypotheses(const RansacResult& result, const std::vector<Vec3f>& sourcePoints,
                               const std::vector<Vec3f>& targetPoints,
                               const std::vector<Correspondence>& correspondences,
                               const std::vector<Vec3f>& verifyPoints, const RadiusGrid& modelGrid,
                               float distanceM, int count, const RansacOptions& options) {
  VerifiedPoses out;
  if (result.ranked.empty()) return out;
  std::vector<YawPose> tried;
  std::size_t bestCount = 0;
  for (const RansacHypothesis& h : result.ranked) {
    if (int(tried.size()) >= std::max(1, count)) break;
    bool seen = false;
    for (const YawPose& t : tried)
      seen = seen || !distinctPoses(t, h.pose, options.distinct, options.headset);
    if (seen) continue;
    tried.push_back(h.pose);
    const YawPose pose =
        refineYawPose(sourcePoints, targetPoints, correspondences, h.pose, options.inlierDistanceM);
    // Counted only as far as it can still beat the best so far.
    const std::size_t inliers =
        countWithinBeating(verifyPoints, pose.matrix(), modelGrid, distanceM, bestCount);
    if (tried.size() == 1 || inliers > bestCount) {
      out.best = pose;
      bestCount = inliers;
    }
  }
  if (distinctPoses(out.best, result.best.pose, options.distinct, options.headset)) {
    out.runnerUp = result.best.pose;
    out.hasRunnerUp = true;
  } else if (result.runnerUp.inliers > 0) {
    out.runnerUp = result.runnerUp.pose;
    out.hasRunnerUp = true;
  }
  return out;
}

}  // namespace plumb
