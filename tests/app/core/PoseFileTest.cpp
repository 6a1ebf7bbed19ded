// A pose given in a file (PoseFile.h): `plumb review --pose-file` takes a rigid
// T_bim_from_world, row-major, and refuses anything else naming the file and the problem.

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <Eigen/Geometry>

#include "core/PoseFile.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

QJsonObject withPose(const Eigen::Matrix4d& m) {
  QJsonArray a;
  for (int k = 0; k < 16; ++k) a.append(m(k / 4, k % 4));
  return QJsonObject{{"T_bim_from_world", a}};
}

Eigen::Matrix4d turnedAndMoved() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(412000.5, 5600000.25, 12.0);
  return m;
}

std::string problemOf(const QJsonObject& json) {
  std::string problem;
  EXPECT_FALSE(poseFromJson(json, &problem));
  return problem;
}

TEST(PoseFile, ARigidPoseReadsBackRowMajor) {
  const Eigen::Matrix4d m = turnedAndMoved();
  const auto pose = poseFromJson(withPose(m), nullptr);
  ASSERT_TRUE(pose);
  EXPECT_EQ(*pose, m);  // the numbers as written, in row-major order
}

TEST(PoseFile, AnythingButARigidPoseIsRefusedWithTheReason) {
  EXPECT_NE(problemOf({}).find("no \"T_bim_from_world\""), std::string::npos);
  QJsonObject fifteen = withPose(turnedAndMoved());
  QJsonArray a = fifteen.value("T_bim_from_world").toArray();
  a.removeLast();
  EXPECT_NE(problemOf({{"T_bim_from_world", a}}).find("16 numbers"), std::string::npos);
  a.append("1");
  EXPECT_NE(problemOf({{"T_bim_from_world", a}}).find("finite number"), std::string::npos);
  Eigen::Matrix4d scaled = turnedAndMoved();
  scaled.topLeftCorner<3, 3>() *= 1.01;  // a centimetre per metre: not metres
  EXPECT_NE(problemOf(withPose(scaled)).find("no scale"), std::string::npos);
  Eigen::Matrix4d mirrored = turnedAndMoved();
  mirrored.col(0) *= -1;
  EXPECT_NE(problemOf(withPose(mirrored)).find("rotation"), std::string::npos);
  Eigen::Matrix4d projective = turnedAndMoved();
  projective(3, 0) = 0.5;
  EXPECT_NE(problemOf(withPose(projective)).find("last row"), std::string::npos);
}

TEST(PoseFile, AFileThatIsNoPoseIsNamedInTheError) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString missing = dir.filePath("missing.json");
  try {
    readPoseFile(missing);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileNotFound);
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos) << e.what();
  }
  const QString notJson = dir.filePath("pose.json");
  {
    QFile f(notJson);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("[1, 2");
  }
  try {
    readPoseFile(notJson);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("pose.json' is not a JSON object"), std::string::npos)
        << e.what();
  }
  {
    QFile f(notJson);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(withPose(turnedAndMoved())).toJson());
  }
  EXPECT_EQ(readPoseFile(notJson), turnedAndMoved());
}

}  // namespace
}  // namespace plumb
