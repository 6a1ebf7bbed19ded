#include "headset/common/Error.h"

namespace plumb {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::FileNotFound:
      return "file-not-found";
    case ErrorCode::FileUnreadable:
      return "file-unreadable";
    case ErrorCode::Truncated:
      return "truncated";
    case ErrorCode::Corrupt:
      return "corrupt";
    case ErrorCode::UnsupportedVersion:
      return "unsupported-version";
    case ErrorCode::UnsupportedFormat:
      return "unsupported-format";
    case ErrorCode::NotABuilding:
      return "not-a-building";
    case ErrorCode::InvalidArgument:
      return "invalid-argument";
    case ErrorCode::WriteFailed:
      return "write-failed";
    case ErrorCode::ExternalTool:
      return "external-tool";
    case ErrorCode::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

}  // namespace plumb
