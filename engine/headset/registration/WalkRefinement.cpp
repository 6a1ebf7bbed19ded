#include "headset/registration/WalkRefinement.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/Sparse>

#include "headset/capture/PosedFusion.h"
#include "headset/registration/Icp.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

/// Frames [first, end) of one stretch, fused and aligned together.
struct Window {
  std::size_t first = 0, end = 0;
  std::size_t stretch = 0;
  double walkedM = 0;  ///< At its middle frame.
};

/// One window's alignment: the correction (turn about the vertical, shift of the window's head)
/// and its information, with the tilt marginalised out (about the head, where a tilt moves
/// nothing: about the pack origin, tens of metres away, it would take the height with it).
struct Measurement {
  std::size_t stretch = 0;
  double walkedM = 0;
  Eigen::Vector3d head = Eigen::Vector3d::Zero();  ///< Pack frame.
  Vector4 correction = Vector4::Zero();            ///< (turn rad, shift x, y, z m)
  Matrix4 information = Matrix4::Zero();
  double weight = 1.0;
};

/// A stretch's knots: where along the walk, and the head there (pack frame).
struct Knots {
  double firstM = 0;
  std::vector<Eigen::Vector3d> heads;
  std::vector<Vector4> prior;  ///< Per knot, the information of "no correction".
  /// Per interval from knot i to i+1: how the review pose changes along it (turn, shift of the
  /// next knot's head), which the true pose's change, tracking's drift alone, barely does.
  std::vector<Vector4> reviewChange;
  std::size_t offset = 0;  ///< Of its first unknown in the whole fit.
};

Matrix4 packFromWorld(const Matrix4& bimFromWorld, const Vec3d& origin) {
  Matrix4 m = bimFromWorld;
  m.topRightCorner<3, 1>() -= origin;
  return m;
}

/// A knot's unknowns (turn, shift at its head) as the correction about the pack origin:
/// t = u + turn x (h_y, -h_x, 0), since the turn about the origin moves the head by turn x
/// (-h_y, h_x, 0).
Matrix4 knotToOrigin(const Eigen::Vector3d& head) {
  Matrix4 b = Matrix4::Identity();
  b(1, 0) = head.y();
  b(2, 0) = -head.x();
  return b;
}

class Refiner {
 public:
  Refiner(const RecordingReader& reader, const PackFile& packFile, const WalkRegistration& walk,
          const FusionOptions& fusion, WalkRefinementOptions options)
      : reader_(reader),
        pack_(packFile.pack()),
        file_(packFile),
        walk_(walk),
        fusion_(fusion),
        o_(std::move(options)) {
    const std::size_t frames = walk.odometry.timestamps.size();
    review_.resize(frames);
    stretchOf_.assign(frames, 0);
    std::size_t stretch = 0, nextBreak = 0;
    for (std::size_t f = 0; f < frames; ++f) {
      while (nextBreak < walk.odometry.breaks.size() &&
             walk.odometry.breaks[nextBreak].frame <= f) {
        ++nextBreak;
        ++stretch;
      }
      stretchOf_[f] = stretch;
      if (const std::optional<Matrix4> r = walk.review(f))
        review_[f] = packFromWorld(*r, pack_.origin);
    }
    stretches_ = stretch + 1;
  }

  RefinedWalk run(const Progress& progress) {
    loadShells();
    const std::vector<Window> windows = cutWindows();
    RefinedWalk out;
    out.windows = windows.size();
    for (std::size_t w = 0; w < windows.size(); ++w) {
      progress.update("refining the walk's poses", double(w) / double(windows.size()));
      if (std::optional<Measurement> m = align(windows[w])) measurements_.push_back(*m);
    }
    out.windowsUsed = measurements_.size();
    placeKnots();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(Eigen::Index(unknowns_));
    for (int pass = 0; unknowns_ > 0 && pass <= o_.reweightings; ++pass) {
      x = solve();
      if (pass < o_.reweightings) reweigh(x);
    }
    apply(x, out);
    progress.update("refining the walk's poses", 1.0);
    return out;
  }

 private:
  Eigen::Vector3d headInPack(std::size_t f) const {
    return (*review_[f] * walk_.odometry.heads[f].homogeneous()).head<3>();
  }

  /// The base levels of the rooms near the walk's head, as one cloud with its grid.
  void loadShells() {
    for (std::size_t w = 0; w < pack_.workspaces.size(); ++w) {
      bool near = false;
      for (std::size_t f = 0; f < review_.size() && !near; f += 5)
        near = review_[f] && pack_.workspaces[w].holds(headInPack(f).cast<float>(), o_.roomMarginM);
      if (!near) continue;
      const PackLevel level = file_.readLevel(w, PackLevelId::Base);
      shellPoints_.insert(shellPoints_.end(), level.points.begin(), level.points.end());
      shellNormals_.insert(shellNormals_.end(), level.normals.begin(), level.normals.end());
    }
    const float largest = *std::max_element(o_.radiiM.begin(), o_.radiiM.end());
    grid_ = std::make_unique<RadiusGrid>(shellPoints_, largest);
  }

  std::vector<Window> cutWindows() const {
    std::vector<Window> out;
    const auto& odo = walk_.odometry;
    const double secondsPerTick = 1e-7;  // FILETIME counts 100 ns
    std::optional<Window> open;
    const auto close = [&] {
      if (!open) return;
      open->walkedM = odo.walkedM[(open->first + open->end - 1) / 2];
      out.push_back(*open);
      open.reset();
    };
    for (std::size_t f = 0; f < review_.size(); ++f) {
      if (!review_[f]) {
        close();
        continue;
      }
      if (open &&
          (stretchOf_[f] != open->stretch || f - open->first >= o_.windowFrames ||
           double(odo.timestamps[f] - odo.timestamps[open->first]) * secondsPerTick >= o_.windowS))
        close();
      if (!open) open = Window{f, f, stretchOf_[f], 0};
      open->end = f + 1;
    }
    close();
    return out;
  }

  std::optional<Measurement> align(const Window& window) const {
    const PosedScan posed = fusePosed(
        reader_, window.first, window.end,
        [&](std::size_t f) -> std::optional<Matrix4> {
          if (!review_[f]) return std::nullopt;
          Matrix4 bim = *review_[f];
          bim.topRightCorner<3, 1>() += pack_.origin;
          return bim;
        },
        fusion_);
    const std::vector<Vec3f>& points = posed.fused.points;
    if (points.size() < 100 || shellPoints_.empty()) return std::nullopt;
    const Eigen::Matrix4f toPack =
        packFromWorld(posed.T_bim_from_world, pack_.origin).cast<float>();
    IcpOptions icp;
    std::vector<Vec3f> source;
    const std::size_t stride = std::max<std::size_t>(1, points.size() / o_.sourcePoints);
    source.reserve(points.size() / stride + 1);
    icp.sourceToSensor.reserve(points.size() / stride + 1);
    const Eigen::Matrix3f toPackRotation = toPack.topLeftCorner<3, 3>();
    for (std::size_t i = 0; i < points.size(); i += stride) {
      source.emplace_back(toPackRotation * points[i] + toPack.topRightCorner<3, 1>());
      icp.sourceToSensor.emplace_back(
          (toPackRotation * (posed.fused.viewpoints[i] - points[i])).normalized());
    }
    for (float r : o_.radiiM) icp.phases.push_back({r, o_.iterationsPerRadius});
    icp.robustScaleM = o_.robustScaleM;
    const IcpResult fit = icpPointToPlane(source, shellPoints_, shellNormals_, *grid_,
                                          Eigen::Matrix4f::Identity(), icp);
    if (fit.fitness < o_.minPairedShare) return std::nullopt;
    const Matrix4 c = fit.transform.cast<double>();
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(c.topLeftCorner<3, 3>()));
    const Eigen::Vector3d rotation = turn.angle() * turn.axis();
    const Eigen::Vector3d head = headInPack((window.first + window.end - 1) / 2);
    const Eigen::Vector3d moved = (c * head.homogeneous()).head<3>() - head;
    if (moved.norm() > o_.maxCorrectionM || turn.angle() > o_.maxCorrectionDeg * kRadPerDeg)
      return std::nullopt;
    // The information of (rotation, shift of the head): the alignment's is of (rotation, shift
    // of the origin), and shift = headShift + head x rotation.
    Eigen::Matrix<double, 6, 6> toOrigin = Eigen::Matrix<double, 6, 6>::Identity();
    toOrigin.block<3, 3>(3, 0) << 0, -head.z(), head.y(), head.z(), 0, -head.x(), -head.y(),
        head.x(), 0;
    const Eigen::Matrix<double, 6, 6> h =
        toOrigin.transpose() * fit.information * toOrigin / (o_.pairSigmaM * o_.pairSigmaM);
    // Its covariance, with what a window's own surfaces cannot tell (a wall built off its
    // design, clutter) added, and the tilt marginalised out (its rows and columns dropped).
    Eigen::Matrix<double, 6, 1> bias;
    bias << Eigen::Vector3d::Constant(std::pow(o_.biasDeg * kRadPerDeg, 2)),
        Eigen::Vector3d::Constant(o_.biasM * o_.biasM);
    const Eigen::Matrix<double, 6, 6> covariance =
        (h + 1e-9 * Eigen::Matrix<double, 6, 6>::Identity()).inverse() +
        Eigen::Matrix<double, 6, 6>(bias.asDiagonal());
    Measurement m;
    m.stretch = window.stretch;
    m.walkedM = window.walkedM;
    m.information = covariance.bottomRightCorner<4, 4>().inverse();
    m.head = head;
    m.correction << rotation.z(), moved.x(), moved.y(), moved.z();
    return m;
  }

  /// Knots every knotM over each stretch's measurements, the head at each from the frame
  /// nearest it along the walk.
  void placeKnots() {
    knots_.assign(stretches_, Knots{});
    std::vector<double> lo(stretches_, 1e300), hi(stretches_, -1e300);
    for (const Measurement& m : measurements_) {
      lo[m.stretch] = std::min(lo[m.stretch], m.walkedM);
      hi[m.stretch] = std::max(hi[m.stretch], m.walkedM);
    }
    unknowns_ = 0;
    for (std::size_t s = 0; s < stretches_; ++s) {
      if (lo[s] > hi[s]) continue;
      Knots& k = knots_[s];
      k.firstM = lo[s];
      k.offset = unknowns_;
      const std::size_t count = std::size_t(std::ceil((hi[s] - lo[s]) / o_.knotM)) + 1;
      std::vector<std::size_t> frames;
      for (std::size_t i = 0; i < count; ++i) {
        frames.push_back(frameNear(s, lo[s] + o_.knotM * i));
        k.heads.push_back(headInPack(frames.back()));
        k.prior.push_back(priorAt(s, lo[s] + o_.knotM * i));
      }
      for (std::size_t i = 0; i + 1 < count; ++i) {
        const Matrix4 change = *review_[frames[i + 1]] * review_[frames[i]]->inverse();
        const Eigen::Vector3d& next = k.heads[i + 1];
        Vector4 c;
        c << std::atan2(change(1, 0), change(0, 0)), (change * next.homogeneous()).head<3>() - next;
        k.reviewChange.push_back(c);
      }
      unknowns_ += 4 * count;
    }
  }

  /// The information of "no correction" at `walkedM`: the review pose is a registration's at
  /// its anchor and drifts from there.
  Vector4 priorAt(std::size_t stretch, double walkedM) const {
    double nearest = 1e300;
    for (const WalkAttempt& a : walk_.attempts)
      if (a.accepted && stretchOf_[a.frame] == stretch)
        nearest = std::min(nearest, std::fabs(a.anchorWalkedM - walkedM));
    const double m = std::min(o_.priorMaxM, o_.priorM + o_.priorShare * nearest);
    const double deg = std::min(o_.priorMaxDeg, o_.priorDeg + o_.priorDegPerM * nearest);
    return {1 / std::pow(deg * kRadPerDeg, 2), 1 / (m * m), 1 / (m * m), 1 / (m * m)};
  }

  std::size_t frameNear(std::size_t stretch, double walkedM) const {
    std::size_t best = 0;
    double bestGap = 1e300;
    for (std::size_t f = 0; f < review_.size(); ++f) {
      if (!review_[f] || stretchOf_[f] != stretch) continue;
      const double gap = std::fabs(walk_.odometry.walkedM[f] - walkedM);
      if (gap < bestGap) {
        bestGap = gap;
        best = f;
      }
    }
    return best;
  }

  /// Where `walkedM` falls among a stretch's knots: the knot before it and the share towards the
  /// next (clamped at the ends).
  std::pair<std::size_t, double> knotAt(const Knots& k, double walkedM) const {
    const double along =
        std::clamp((walkedM - k.firstM) / o_.knotM, 0.0, double(k.heads.size() - 1));
    const std::size_t i = std::min(std::size_t(along), k.heads.size() > 1 ? k.heads.size() - 2 : 0);
    return {i, k.heads.size() > 1 ? along - double(i) : 0.0};
  }

  /// The rows mapping the unknowns to the correction at `walkedM` (4 x unknowns, two blocks).
  void rowsAt(const Knots& k, double walkedM, Eigen::Matrix4d& first, Eigen::Matrix4d& second,
              std::size_t& column) const {
    const auto [i, a] = knotAt(k, walkedM);
    column = k.offset + 4 * i;
    first = (1 - a) * knotToOrigin(k.heads[i]);
    second = k.heads.size() > 1 ? Matrix4(a * knotToOrigin(k.heads[i + 1])) : Matrix4::Zero();
  }

  /// The same, as the correction of `head`'s shift (not the origin's).
  void rowsAtHead(const Knots& k, double walkedM, const Eigen::Vector3d& head, Matrix4& first,
                  Matrix4& second, std::size_t& column) const {
    rowsAt(k, walkedM, first, second, column);
    const Matrix4 toHead = knotToOrigin(head).inverse();
    first = toHead * first;
    second = toHead * second;
  }

  Eigen::VectorXd solve() const {
    using Triplet = Eigen::Triplet<double>;
    std::vector<Triplet> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(unknowns_));
    const auto addBlock = [&](std::size_t r, std::size_t c, const Matrix4& block) {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (block(i, j) != 0) entries.emplace_back(int(r) + i, int(c) + j, block(i, j));
    };
    for (const Measurement& m : measurements_) {
      const Knots& k = knots_[m.stretch];
      Matrix4 a0, a1;
      std::size_t column = 0;
      rowsAtHead(k, m.walkedM, m.head, a0, a1, column);
      const Matrix4 h = m.weight * m.information;
      addBlock(column, column, a0.transpose() * h * a0);
      rhs.segment<4>(Eigen::Index(column)) += a0.transpose() * h * m.correction;
      if (k.heads.size() > 1) {
        addBlock(column, column + 4, a0.transpose() * h * a1);
        addBlock(column + 4, column, a1.transpose() * h * a0);
        addBlock(column + 4, column + 4, a1.transpose() * h * a1);
        rhs.segment<4>(Eigen::Index(column + 4)) += a1.transpose() * h * m.correction;
      }
    }
    const Vector4 drift(1 / std::pow(o_.driftDegPerM * o_.knotM * kRadPerDeg, 2),
                        1 / std::pow(o_.driftShare * o_.knotM, 2),
                        1 / std::pow(o_.driftShare * o_.knotM, 2),
                        1 / std::pow(o_.driftShare * o_.knotM, 2));
    for (const Knots& k : knots_) {
      for (std::size_t i = 0; i < k.heads.size(); ++i) {
        addBlock(k.offset + 4 * i, k.offset + 4 * i, Matrix4(k.prior[i].asDiagonal()));
        if (i + 1 >= k.heads.size()) continue;
        // The true pose's change from knot i to i+1, as the next head's: e = x[i+1] - G x[i] +
        // reviewChange, G moving knot i's correction to the next head. Drift alone: small.
        const Matrix4 g = knotToOrigin(k.heads[i + 1]).inverse() * knotToOrigin(k.heads[i]);
        const Matrix4 w = drift.asDiagonal();
        const std::size_t a0 = k.offset + 4 * i, a1 = a0 + 4;
        addBlock(a0, a0, g.transpose() * w * g);
        addBlock(a0, a1, -g.transpose() * w);
        addBlock(a1, a0, -w * g);
        addBlock(a1, a1, w);
        rhs.segment<4>(Eigen::Index(a0)) += g.transpose() * w * k.reviewChange[i];
        rhs.segment<4>(Eigen::Index(a1)) -= w * k.reviewChange[i];
      }
    }
    const auto size = Eigen::Index(unknowns_);
    Eigen::SparseMatrix<double> normal(size, size);
    normal.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
    if (ldlt.info() != Eigen::Success) return Eigen::VectorXd::Zero(Eigen::Index(unknowns_));
    return ldlt.solve(rhs);
  }

  /// The fitted correction at `walkedM`: about the origin, or as `head`'s shift.
  Vector4 correctionAt(const Eigen::VectorXd& x, const Knots& k, double walkedM,
                       const std::optional<Eigen::Vector3d>& head = std::nullopt) const {
    Matrix4 a0, a1;
    std::size_t column = 0;
    if (head)
      rowsAtHead(k, walkedM, *head, a0, a1, column);
    else
      rowsAt(k, walkedM, a0, a1, column);
    Vector4 c = a0 * x.segment<4>(Eigen::Index(column));
    if (k.heads.size() > 1) c += a1 * x.segment<4>(Eigen::Index(column + 4));
    return c;
  }

  /// Windows far off the fit (by their own information) count for less in the next.
  void reweigh(const Eigen::VectorXd& x) {
    for (Measurement& m : measurements_) {
      const Vector4 r = correctionAt(x, knots_[m.stretch], m.walkedM, m.head) - m.correction;
      const double distance = std::sqrt(std::max(0.0, r.dot(m.information * r)));
      m.weight = distance > o_.outlierSigmas ? o_.outlierSigmas / distance : 1.0;
    }
  }

  void apply(const Eigen::VectorXd& x, RefinedWalk& out) const {
    const std::size_t frames = review_.size();
    out.poses.assign(frames, Matrix4::Identity());
    out.hasPose.assign(frames, 0);
    std::vector<double> moved;
    for (std::size_t f = 0; f < frames; ++f) {
      if (!review_[f]) continue;
      Matrix4 pose = *review_[f];
      const Knots& k = knots_[stretchOf_[f]];
      if (!k.heads.empty()) {
        const Vector4 c = correctionAt(x, k, walk_.odometry.walkedM[f]);
        Matrix4 correction = Matrix4::Identity();
        correction.topLeftCorner<3, 3>() =
            Eigen::AngleAxisd(c(0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        correction.topRightCorner<3, 1>() = c.tail<3>();
        const Eigen::Vector3d head = headInPack(f);
        moved.push_back(((correction * head.homogeneous()).head<3>() - head).norm());
        pose = correction * pose;
      }
      pose.topRightCorner<3, 1>() += pack_.origin;
      out.poses[f] = pose;
      out.hasPose[f] = 1;
    }
    if (!moved.empty()) {
      std::nth_element(moved.begin(), moved.begin() + moved.size() / 2, moved.end());
      out.medianCorrectionM = moved[moved.size() / 2];
    }
  }

  const RecordingReader& reader_;
  const Pack& pack_;
  const PackFile& file_;
  const WalkRegistration& walk_;
  FusionOptions fusion_;
  WalkRefinementOptions o_;
  std::vector<std::optional<Matrix4>> review_;  ///< Pack frame.
  std::vector<std::size_t> stretchOf_;
  std::size_t stretches_ = 1;
  std::vector<Vec3f> shellPoints_, shellNormals_;
  std::unique_ptr<RadiusGrid> grid_;
  std::vector<Measurement> measurements_;
  std::vector<Knots> knots_;
  std::size_t unknowns_ = 0;
};

}  // namespace

std::optional<Eigen::Matrix4d> RefinedWalk::at(std::size_t frame) const {
  if (frame >= hasPose.size() || !hasPose[frame]) return std::nullopt;
  return poses[frame];
}

RefinedWalk refineWalk(const RecordingReader& reader, const PackFile& packFile,
                       const WalkRegistration& walk, const FusionOptions& fusion,
                       const WalkRefinementOptions& options, const Progress& progress) {
  return Refiner(reader, packFile, walk, fusion, options).run(progress);
}

}  // namespace plumb
