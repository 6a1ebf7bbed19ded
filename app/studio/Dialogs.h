#pragma once
// Every file and message dialog Plumb Studio shows goes through this interface, so that GUI
// tests can answer them in advance (as KeePassXC's tests do) instead of driving modal windows.

#include <QString>
#include <memory>
#include <optional>

class QWidget;

namespace plumb::studio {

class Dialogs {
 public:
  virtual ~Dialogs() = default;
  virtual QString openFileName(QWidget* parent, const QString& title, const QString& filter) = 0;
  virtual QString saveFileName(QWidget* parent, const QString& title, const QString& filter) = 0;
  virtual QString existingFolder(QWidget* parent, const QString& title) = 0;
  /// What happened and what to do about it.
  virtual void error(QWidget* parent, const QString& title, const QString& text) = 0;
  virtual bool confirm(QWidget* parent, const QString& title, const QString& text) = 0;

  struct NewDevice {
    QString name, url, user;
  };
  /// Asks for a headset's name, Device Portal address and user; nothing when cancelled.
  virtual std::optional<NewDevice> newDevice(QWidget* parent) = 0;
  /// The Device Portal password of `device` (kept in memory only); empty when cancelled.
  virtual QString password(QWidget* parent, const QString& device) = 0;
  /// How a coordinator's topics are brought up to date with the review.
  struct TopicUpdate {
    enum class Version { AsTheArchive, Bcf21, Bcf30 } version = Version::AsTheArchive;
    bool closeVerified = false;  ///< Close the topics now verified within tolerance.
  };
  /// Asks how to update the topics of `archive` (its file name) with the review; nothing when
  /// cancelled.
  virtual std::optional<TopicUpdate> topicUpdate(QWidget* parent, const QString& archive) = 0;
  /// Trust on first use: shows the certificate's fingerprint; true trusts and pins it.
  virtual bool trustCertificate(QWidget* parent, const QString& device,
                                const QString& fingerprint) = 0;
};

/// The real dialogs (QFileDialog, QMessageBox).
std::unique_ptr<Dialogs> systemDialogs();

}  // namespace plumb::studio
