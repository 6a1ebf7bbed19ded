#include "report/AtomicPdf.h"

#include <unistd.h>

#include <filesystem>

#include "headset/common/Error.h"

namespace plumb {

void writePdfAtomically(const std::string& path, const std::function<void(QPdfWriter&)>& draw) {
  const std::string temporary = path + ".partial-" + std::to_string(getpid());
  std::error_code ec;
  try {
    QPdfWriter writer(QString::fromStdString(temporary));
    writer.setCreator(QStringLiteral("Plumb"));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    draw(writer);
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
  if (!std::filesystem::exists(temporary) || std::filesystem::file_size(temporary) == 0) {
    std::filesystem::remove(temporary, ec);
    throw Error(ErrorCode::WriteFailed, path, "the PDF could not be written");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Error(ErrorCode::WriteFailed, path, ec.message());
  }
}

}  // namespace plumb
