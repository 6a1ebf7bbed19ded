#include "studio/Dialogs.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>

namespace plumb::studio {
namespace {

class SystemDialogs : public Dialogs {
 public:
  QString openFileName(QWidget* parent, const QString& title, const QString& filter) override {
    return QFileDialog::getOpenFileName(parent, title, QString(), filter);
  }
  QString saveFileName(QWidget* parent, const QString& title, const QString& filter) override {
    return QFileDialog::getSaveFileName(parent, title, QString(), filter);
  }
  QString existingFolder(QWidget* parent, const QString& title) override {
    return QFileDialog::getExistingDirectory(parent, title);
  }
  void error(QWidget* parent, const QString& title, const QString& text) override {
    QMessageBox::critical(parent, title, text);
  }
  bool confirm(QWidget* parent, const QString& title, const QString& text) override {
    return QMessageBox::question(parent, title, text) == QMessageBox::Yes;
  }
  std::optional<NewDevice> newDevice(QWidget* parent) override {
    QDialog dialog(parent);
    dialog.setWindowTitle(QObject::tr("Add a headset"));
    auto* name = new QLineEdit(&dialog);
    auto* url = new QLineEdit(QStringLiteral("https://"), &dialog);
    auto* user = new QLineEdit(&dialog);
    url->setToolTip(
        QObject::tr("The Device Portal address: https://IP on Wi-Fi, "
                    "http://127.0.0.1:10080 over USB"));
    auto* form = new QFormLayout(&dialog);
    form->addRow(QObject::tr("Name"), name);
    form->addRow(QObject::tr("Address"), url);
    form->addRow(QObject::tr("User"), user);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted || name->text().trimmed().isEmpty()) return std::nullopt;
    return NewDevice{name->text().trimmed(), url->text().trimmed(), user->text().trimmed()};
  }
  std::optional<TopicUpdate> topicUpdate(QWidget* parent, const QString& archive) override {
    QDialog dialog(parent);
    dialog.setWindowTitle(QObject::tr("Update the topics"));
    auto* about = new QLabel(
        QObject::tr("Plumb adds this review to the topics of %1: the figures of findings still "
                    "there, 'verified' on elements now within tolerance, new topics for new "
                    "findings. The result is a new file; %1 stays as it is.")
            .arg(archive),
        &dialog);
    about->setWordWrap(true);
    auto* version = new QComboBox(&dialog);
    version->addItems(
        {QObject::tr("As the archive"), QObject::tr("BCF 2.1"), QObject::tr("BCF 3.0")});
    auto* close = new QCheckBox(QObject::tr("Close the topics verified within tolerance"), &dialog);
    close->setToolTip(
        QObject::tr("With the closed status the archive's extensions name. Left unticked, the "
                    "coordinator decides in the tracker."));
    auto* form = new QFormLayout(&dialog);
    form->addRow(about);
    form->addRow(QObject::tr("Version"), version);
    form->addRow(close);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return TopicUpdate{TopicUpdate::Version(version->currentIndex()), close->isChecked()};
  }
  QString password(QWidget* parent, const QString& device) override {
    return QInputDialog::getText(
        parent, QObject::tr("Device Portal password"),
        QObject::tr("Password for %1 (kept only while Plumb Studio runs):").arg(device),
        QLineEdit::Password);
  }
  bool trustCertificate(QWidget* parent, const QString& device,
                        const QString& fingerprint) override {
    return QMessageBox::question(
               parent, QObject::tr("Trust this headset?"),
               QObject::tr(
                   "<p>%1 presents a certificate Plumb has not seen before.</p><p>SHA-256:<br>"
                   "<tt>%2</tt></p><p>Compare it with the fingerprint the headset shows "
                   "(Device Portal, Security). Trust it and remember it?</p>")
                   .arg(device.toHtmlEscaped(), fingerprint)) == QMessageBox::Yes;
  }
};

}  // namespace

std::unique_ptr<Dialogs> systemDialogs() {
  return std::make_unique<SystemDialogs>();
}

}  // namespace plumb::studio
