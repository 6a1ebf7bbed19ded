#include "cli/CliSupport.h"

#include <unistd.h>
#include <QJsonDocument>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>

#include "core/ErrorText.h"
#include "device/DeviceError.h"

namespace plumb::cli {
namespace {

std::atomic<bool> gCancel{false};

extern "C" void onInterrupt(int /*signal*/) {
  gCancel.store(true);
}

}  // namespace

Progress consoleProgress(bool quiet) {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  Progress progress;
  progress.cancel = &gCancel;
  if (quiet) return progress;
  const bool terminal = isatty(fileno(stderr)) != 0;
  auto lastStage = std::make_shared<std::string>();
  auto lastPercent = std::make_shared<int>(-1);
  progress.report = [terminal, lastStage, lastPercent](const std::string& stage, double fraction) {
    const int percent = int(fraction * 100.0 + 0.5);
    if (terminal) {
      if (stage == *lastStage && percent == *lastPercent) return;
      const int filled = percent / 5;
      std::fprintf(stderr, "\r%-32s [%-20s] %3d%%", stage.c_str(),
                   std::string(std::size_t(filled), '#').c_str(), percent);
      if (percent >= 100) std::fprintf(stderr, "\n");
    } else if (stage != *lastStage) {
      std::fprintf(stderr, "plumb: %s...\n", stage.c_str());
    }
    std::fflush(stderr);
    *lastStage = stage;
    *lastPercent = percent;
  };
  return progress;
}

int runGuarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& error) {
    std::fprintf(stderr, "\nplumb: %s\n", qPrintable(userMessage(error)));
    return error.code() == ErrorCode::Cancelled ? kExitCancelled : kExitFailed;
  } catch (const device::DeviceError& error) {
    std::fprintf(stderr, "\nplumb: %s\n", qPrintable(error.message()));
    return error.kind() == device::DeviceError::Kind::Cancelled ? kExitCancelled : kExitFailed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "\nplumb: out of memory\n");
    return kExitFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nplumb: unexpected error: %s\n", e.what());
    return kExitFailed;
  }
}

void printJson(const QJsonObject& object) {
  std::printf("%s\n", QJsonDocument(object).toJson(QJsonDocument::Indented).constData());
}

void printLine(const QString& text) {
  std::printf("%s\n", qPrintable(text));
}

}  // namespace plumb::cli
