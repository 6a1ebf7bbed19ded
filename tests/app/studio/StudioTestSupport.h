#pragma once
// What Plumb Studio's GUI test (StudioTest.cpp) works with: dialog answers set in advance, an
// event-loop stall meter, colour checks on screenshots, and the site every workflow starts
// from, made once by the command line.

#include <QColor>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QStringList>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <deque>
#include <optional>
#include <vector>

#include "report/ReviewPresentation.h"
#include "studio/Dialogs.h"

namespace studio_test {

// What the test answers Studio's dialogs with, set before the action that asks: one queue per
// kind of dialog, so that a dialog added elsewhere shifts no other answer.
class DialogAnswers {
 public:
  using NewDevice = plumb::studio::Dialogs::NewDevice;
  using TopicUpdate = plumb::studio::Dialogs::TopicUpdate;
  void setNextFileName(const QString& path) { fileNames_.push_back(path); }
  /// Yes or no, to a confirmation or to the certificate a headset shows.
  void setNextAnswer(bool yes) { answers_.push_back(yes); }
  void setNextDevice(const NewDevice& device) { devices_.push_back(device); }
  void setNextPassword(const QString& password) { passwords_.push_back(password); }
  void setNextTopicUpdate(const TopicUpdate& how) { topicUpdates_.push_back(how); }
  QString takeFileName() { return take(fileNames_).value_or(QString()); }
  bool takeAnswer() { return take(answers_).value_or(false); }
  std::optional<NewDevice> takeDevice() { return take(devices_); }
  QString takePassword() { return take(passwords_).value_or(QString()); }
  std::optional<TopicUpdate> takeTopicUpdate() { return take(topicUpdates_); }
  /// How many answers no dialog asked for.
  std::size_t unused() const {
    return fileNames_.size() + answers_.size() + devices_.size() + passwords_.size() +
           topicUpdates_.size();
  }
  void clear() { *this = DialogAnswers(); }

 private:
  template <typename T>
  static std::optional<T> take(std::deque<T>& queue) {
    if (queue.empty()) return std::nullopt;
    T next = queue.front();
    queue.pop_front();
    return next;
  }
  std::deque<QString> fileNames_, passwords_;
  std::deque<bool> answers_;
  std::deque<NewDevice> devices_;
  std::deque<TopicUpdate> topicUpdates_;
};

// Answers the dialogs from a DialogAnswers and collects error dialogs instead of showing them.
class PresetDialogs : public plumb::studio::Dialogs {
 public:
  PresetDialogs(DialogAnswers* answers, QStringList* errors) : answers_(answers), errors_(errors) {}
  QString openFileName(QWidget*, const QString&, const QString&) override {
    return answers_->takeFileName();
  }
  QString saveFileName(QWidget*, const QString&, const QString&) override {
    return answers_->takeFileName();
  }
  QString existingFolder(QWidget*, const QString&) override { return answers_->takeFileName(); }
  void error(QWidget*, const QString& title, const QString& text) override {
    errors_->append(title + QStringLiteral(": ") + text);
  }
  bool confirm(QWidget*, const QString&, const QString&) override { return answers_->takeAnswer(); }
  std::optional<NewDevice> newDevice(QWidget*) override { return answers_->takeDevice(); }
  QString password(QWidget*, const QString&) override { return answers_->takePassword(); }
  std::optional<TopicUpdate> topicUpdate(QWidget*, const QString&) override {
    return answers_->takeTopicUpdate();
  }
  bool trustCertificate(QWidget*, const QString&, const QString&) override {
    return answers_->takeAnswer();
  }

 private:
  DialogAnswers* answers_;
  QStringList* errors_;
};

// The longest gap between ticks of a 5 ms timer: how long the event loop was blocked.
class StallMeter : public QObject {
 public:
  StallMeter() {
    connect(&timer_, &QTimer::timeout, this, [this] {
      if (clock_.isValid()) {
        const qint64 gap = clock_.restart();
        longest_ = std::max(longest_, gap);
      } else {
        clock_.start();
      }
    });
    timer_.start(5);
  }
  qint64 longestMs() const { return longest_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 longest_ = 0;
};

// Whether a colour lies on the deviation colour scale (saturated; the model is grey).
inline bool onDeviationScale(const QColor& c) {
  static const std::vector<QColor> scale = [] {
    std::vector<QColor> colours;
    for (int i = 0; i <= 32; ++i)
      colours.push_back(plumb::deviationColour((i / 16.0 - 1) * 0.05, 0.05));
    return colours;
  }();
  if (c.saturation() < 120) return false;
  return std::any_of(scale.begin(), scale.end(), [&](const QColor& s) {
    return std::abs(c.red() - s.red()) + std::abs(c.green() - s.green()) +
               std::abs(c.blue() - s.blue()) <
           30;
  });
}

// Sampled pixels whose colour lies on the deviation colour scale.
inline int heatmapPixels(const QImage& image) {
  int count = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) count += onDeviationScale(image.pixelColor(x, y));
  return count;
}

// The share of the image's width between the leftmost and the rightmost heatmap pixel.
inline double heatmapWidthShare(const QImage& image) {
  int left = image.width(), right = -1;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      if (onDeviationScale(image.pixelColor(x, y))) {
        left = std::min(left, x);
        right = std::max(right, x);
      }
  return right < left ? 0.0 : double(right - left) / image.width();
}

inline bool runPlumb(const QStringList& args, QString* problem) {
  QProcess p;
  p.start(QStringLiteral(PLUMB_CLI), args);
  if (!p.waitForFinished(300000) || p.exitCode() != 0) {
    *problem = QStringLiteral("plumb ") + args.join(QLatin1Char(' ')) + QStringLiteral(": ") +
               QString::fromUtf8(p.readAllStandardError());
    return false;
  }
  return true;
}

inline int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  return colours.size();
}

// The site every workflow starts from, made once by the command line: a generated lab of four
// rooms, its pack (probes 0.6 m apart, as the pack workflow builds it by hand), and a session
// recorded in room 1 of a site with clutter, as sites are.
class SiteFixture {
 public:
  static QString file(const QString& name) { return QDir(dir().path()).filePath(name); }
  /// Makes the site; false, saying why, when the command line fails.
  static bool make(QString* problem) {
    if (!dir().isValid()) {
      *problem = QStringLiteral("no temporary folder");
      return false;
    }
    QFile clutter(file(QStringLiteral("clutter.json")));
    if (!clutter.open(QIODevice::WriteOnly)) {
      *problem = clutter.fileName() + QStringLiteral(": cannot write");
      return false;
    }
    clutter.write(R"({"clutter": [{"kind": "pallet", "count": 2}, {"kind": "person", "count": 1}],
                    "seed": 3})");
    clutter.close();
    return runPlumb({QStringLiteral("synth"), QStringLiteral("lab"), QStringLiteral("--rooms"),
                     QStringLiteral("4"), QStringLiteral("--seed"), QStringLiteral("3"),
                     QStringLiteral("-o"), file(QStringLiteral("site"))},
                    problem) &&
           runPlumb({QStringLiteral("prepare"), file(QStringLiteral("site/model.glb")),
                     QStringLiteral("--probe"), QStringLiteral("0.6"), QStringLiteral("-q"),
                     QStringLiteral("-o"), file(QStringLiteral("site.plumbpack"))},
                    problem) &&
           runPlumb({QStringLiteral("simulate"), QStringLiteral("--model"),
                     file(QStringLiteral("site/model.glb")), QStringLiteral("--pack"),
                     file(QStringLiteral("site.plumbpack")), QStringLiteral("--room"),
                     QStringLiteral("1"), QStringLiteral("--deviations"),
                     file(QStringLiteral("clutter.json")), QStringLiteral("-o"),
                     file(QStringLiteral("session"))},
                    problem);
  }

 private:
  static QTemporaryDir& dir() {
    static QTemporaryDir folder;
    return folder;
  }
};

// Copies the files of folder `from` into a new folder `to`.
inline bool copyFolder(const QString& from, const QString& to) {
  if (!QDir().mkpath(to)) return false;
  for (const QString& name : QDir(from).entryList(QDir::Files))
    if (!QFile::copy(QDir(from).filePath(name), QDir(to).filePath(name))) return false;
  return true;
}

}  // namespace studio_test
