#include "report/CoordinatorBcf.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>

#include "headset/common/Error.h"
#include "report/BcfConvert.h"
#include "report/BcfMerge.h"

namespace plumb {
namespace {

std::string versionName(BcfVersion v) {
  return v == BcfVersion::V3_0 ? "3.0" : "2.1";
}

bool samePath(const std::string& a, const std::string& b) {
  const QFileInfo fa(QString::fromStdString(a)), fb(QString::fromStdString(b));
  return fa.absoluteFilePath() == fb.absoluteFilePath() ||
         (fa.exists() && fb.exists() && fa.canonicalFilePath() == fb.canonicalFilePath());
}

}  // namespace

std::vector<std::string> bcfArchivesAt(const std::string& path) {
  const QFileInfo info(QString::fromStdString(path));
  if (!info.exists()) throw Error(ErrorCode::FileNotFound, path, "no such file or folder");
  if (!info.isDir()) return {path};
  std::vector<std::string> archives;
  const QDir folder(info.absoluteFilePath());
  for (const QFileInfo& f : folder.entryInfoList(QDir::Files, QDir::Name))
    if (f.suffix().compare(QLatin1String("bcf"), Qt::CaseInsensitive) == 0 ||
        f.suffix().compare(QLatin1String("bcfzip"), Qt::CaseInsensitive) == 0)
      archives.push_back(f.filePath().toStdString());
  if (archives.empty())
    throw Error(ErrorCode::FileNotFound, path, "the folder holds no .bcf or .bcfzip archive");
  return archives;
}

CoordinatorBcfResult updateCoordinatorBcf(const CoordinatorBcfRequest& request,
                                          const ReviewOutcome& review,
                                          const ReviewReportOptions& report) {
  CoordinatorBcfResult result;
  result.inputs = bcfArchivesAt(request.input);
  for (const CoordinatorBcfOutput& out : request.outputs)
    for (const std::string& in : result.inputs)
      if (samePath(out.path, in))
        throw Error(ErrorCode::InvalidArgument, out.path,
                    "is a coordinator's archive read for the update; write the update to a new "
                    "file");
  std::vector<NamedBcfArchive> archives;
  for (const std::string& path : result.inputs)
    archives.push_back(
        {QFileInfo(QString::fromStdString(path)).fileName().toStdString(), readBcf(path)});
  // One version for the merge: the inputs', or the newer when they differ.
  BcfVersion version = bcfVersionOf(archives.front().archive);
  for (const NamedBcfArchive& a : archives)
    if (bcfVersionOf(a.archive) != version) {
      version = BcfVersion::V3_0;
      result.notes.emplace_back("the archives are in BCF 2.1 and 3.0; they are merged as 3.0");
      break;
    }
  BcfMergeResult merged = mergeBcf(archives, version, report.bcf3Colouring);
  result.topicsInSeveral = merged.topicsInSeveral;
  result.notes.insert(result.notes.end(), merged.notes.begin(), merged.notes.end());
  result.summary = updateBcf(merged.archive, review, report, request.update);
  if (!result.summary.note.empty()) result.notes.insert(result.notes.begin(), result.summary.note);
  for (const CoordinatorBcfOutput& out : request.outputs) {
    const BcfVersion v = out.version.value_or(version);
    BcfConversion c = convertBcf(merged.archive, v, report.bcf3Colouring);
    for (const std::string& n : c.notes) result.notes.push_back(out.path + ": " + n);
    writeBcfArchive(out.path, c.archive);
    result.written.emplace_back(out.path, versionName(v));
  }
  return result;
}

}  // namespace plumb
