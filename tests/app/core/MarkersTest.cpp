// QR markers authored on the desktop: placed on a wall from the pack's own surface points,
// refused where a HoloLens could not use them, spread automatically, kept in the pack, and
// printed on a sheet whose codes decode to their ids at their stated size.

#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QImage>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <filesystem>

#include "TestSupport.h"
#include "core/PackMarkers.h"
#include "desktop/markers/MarkerPlacement.h"
#include "desktop/markers/QrCode.h"
#include "desktop/pack/PackWriter.h"
#include "desktop/prep/SitePreparer.h"
#include "engine/desktop/BoxModels.h"
#include "headset/pack/PackReader.h"
#include "report/MarkerSheet.h"

namespace plumb {
namespace {

class Markers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The sheet is drawn with QPainter: a GUI application, without a display.
    static int argc = 1;
    static char name[] = "app_markers_test";
    static char* argv[] = {name, nullptr};
    qputenv("QT_QPA_PLATFORM", "offscreen");
    if (!QGuiApplication::instance()) new QGuiApplication(argc, argv);
    const Model model = test::twoRoomModel(false);
    SitePreparer preparer(model);
    PackParameters p;
    p.rays = 100;
    pack_ = new Pack(preparer.prepare(p).pack);
  }
  static void TearDownTestSuite() { delete pack_; }
  static std::string globalIdOf(const std::string& name) {
    for (const PackElement& e : pack_->elements)
      if (e.name == name) return e.globalId;
    return {};
  }
  static Pack* pack_;
};
Pack* Markers::pack_ = nullptr;

TEST_F(Markers, AMarkerTakesTheOrientationOfItsWall) {
  // The north wall's inner face is the plane y = 4, facing -Y into the rooms.
  MarkerRequest request{"M01", globalIdOf("North"), Vec3d(2.0, 3.9, 1.5), 0.15};
  const PackMarker m = placeMarker(*pack_, request);
  EXPECT_LT((m.centreBim() - Vec3d(2.0, 4.0, 1.5)).norm(), 0.01);  // put on the surface
  const Vec3d z = m.T_bim_from_marker.block<3, 1>(0, 2), y = m.T_bim_from_marker.block<3, 1>(0, 1);
  EXPECT_LT((z - Vec3d(0, 1, 0)).norm(), 0.01);   // +z into the wall
  EXPECT_LT((y - Vec3d(0, 0, -1)).norm(), 0.01);  // +y down
  EXPECT_EQ(pack_->elements[m.element].name, "North");
  ASSERT_GE(m.workspace, 0);
  EXPECT_NE(pack_->workspaces[std::size_t(m.workspace)].name.find("A101"), std::string::npos);

  // Refused: an unknown element, a point far from it, a code too small, an id taken, and a
  // place astride the door's edge.
  const auto refused = [&](MarkerRequest r, const Pack& pack = *pack_) {
    EXPECT_THROW(placeMarker(pack, r), Error) << r.id << " " << r.elementGlobalId;
  };
  refused({"M02", "0000000000000000000000", Vec3d(2, 4, 1.5), 0.15});
  refused({"M02", globalIdOf("North"), Vec3d(2, 2, 1.5), 0.15});
  refused({"M02", globalIdOf("North"), Vec3d(2, 4, 1.5), 0.04});
  Pack withOne = *pack_;
  withOne.markers.push_back(m);
  refused({"M01", globalIdOf("North"), Vec3d(3, 4, 1.5), 0.15}, withOne);
  refused({"M02", globalIdOf("Middle-A"), Vec3d(3.995, 1.45, 1.5), 0.25});
}

TEST_F(Markers, AutomaticPlacementSpreadsMarkersOverTheRooms) {
  AutoMarkerOptions options;
  options.count = 4;
  const std::vector<PackMarker> markers = placeMarkersAutomatically(*pack_, options);
  ASSERT_EQ(markers.size(), 4u);
  std::set<int> rooms;
  for (const PackMarker& m : markers) {
    rooms.insert(m.workspace);
    EXPECT_NEAR(m.centreBim().z(), 1.5, 0.16) << m.id;
    EXPECT_EQ(pack_->elements[m.element].type, "IfcWall") << m.id;
    EXPECT_NEAR(m.T_bim_from_marker(2, 2), 0.0, 0.05) << m.id;  // on a vertical surface
  }
  EXPECT_EQ(rooms.size(), 2u);
  EXPECT_EQ(markers[0].id, "M01");
  EXPECT_EQ(markers[3].id, "M04");
  // Markers in the same room are far apart.
  for (std::size_t a = 0; a < markers.size(); ++a)
    for (std::size_t b = a + 1; b < markers.size(); ++b)
      if (markers[a].workspace == markers[b].workspace) {
        EXPECT_GT((markers[a].centreBim() - markers[b].centreBim()).norm(), 2.0);
      }
}

TEST_F(Markers, ThePackKeepsThemAndTheSheetDecodesToThemAtTheirSize) {
  const test::TempDir dir;
  const QString packPath = QString::fromStdString(dir.file("site.plumbpack"));
  writePackFile(*pack_, packPath.toStdString());
  std::vector<PackMarker> markers = {
      placeMarker(*pack_, {"M01", globalIdOf("North"), Vec3d(2.0, 4.0, 1.5), 0.15}),
      placeMarker(*pack_, {"M02", globalIdOf("East"), Vec3d(8.2, 2.0, 1.4), 0.08}),
      placeMarker(*pack_, {"M03", globalIdOf("South"), Vec3d(6.0, 0.0, 1.5), 0.22})};
  rewritePackMarkers(packPath, markers);
  const Pack back = readPackFile(packPath.toStdString());
  ASSERT_EQ(back.markers.size(), 3u);
  const QJsonArray json = markersJson(back);
  EXPECT_FALSE(json[0].toObject().contains(QStringLiteral("advice")));
  EXPECT_TRUE(json[1].toObject().contains(QStringLiteral("advice")));  // under 10 cm

  const std::string pdf = dir.file("markers.pdf");
  writeMarkerSheet(pdf, back);
  ASSERT_TRUE(std::filesystem::file_size(pdf) > 0);
  const QString pdftoppm = QStandardPaths::findExecutable(QStringLiteral("pdftoppm"));
  if (pdftoppm.isEmpty()) GTEST_SKIP() << "pdftoppm (poppler-utils) is not installed";
  const int dpi = 300;
  QProcess render;
  render.start(pdftoppm, {QStringLiteral("-r"), QString::number(dpi), QStringLiteral("-gray"),
                          QStringLiteral("-png"), QString::fromStdString(pdf),
                          QString::fromStdString(dir.file("page"))});
  ASSERT_TRUE(render.waitForFinished(60000));
  ASSERT_EQ(render.exitCode(), 0) << render.readAllStandardError().toStdString();
  for (std::size_t k = 0; k < back.markers.size(); ++k) {
    const QImage page(QString::fromStdString(dir.file("page-" + std::to_string(k + 1) + ".png")));
    ASSERT_FALSE(page.isNull()) << "page " << k + 1;
    const QImage grey = page.convertToFormat(QImage::Format_Grayscale8);
    GreyImage image;
    image.width = grey.width();
    image.height = grey.height();
    for (int y = 0; y < grey.height(); ++y)
      image.pixels.insert(image.pixels.end(), grey.constScanLine(y),
                          grey.constScanLine(y) + grey.width());
    const std::vector<FoundQr> found = detectQrCodes(image);
    ASSERT_EQ(found.size(), 1u) << "page " << k + 1;
    EXPECT_EQ(found[0].text, back.markers[k].id);
    double side = 0;
    for (std::size_t c = 0; c < 4; ++c)
      side += (found[0].corners[(c + 1) % 4] - found[0].corners[c]).norm() / 4;
    const double printedMm = side / dpi * 25.4;
    std::printf("%s: printed side %.2f mm for %.0f mm\n", found[0].text.c_str(), printedMm,
                back.markers[k].sizeM * 1000);
    EXPECT_NEAR(printedMm, back.markers[k].sizeM * 1000, back.markers[k].sizeM * 1000 * 0.01);
  }
}

}  // namespace
}  // namespace plumb
