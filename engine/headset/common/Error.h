#pragma once
// Typed errors of the engine. The engine never prints user-facing sentences: it throws an Error
// with a code, the file concerned (when there is one) and a technical detail. The app turns
// these into messages.

#include <stdexcept>
#include <string>

namespace plumb {

enum class ErrorCode {
  FileNotFound,        ///< The file does not exist or cannot be opened.
  FileUnreadable,      ///< The file exists but its content cannot be parsed.
  Truncated,           ///< The file ends before its declared content.
  Corrupt,             ///< The content hash or a structural check failed.
  UnsupportedVersion,  ///< Written by a newer Plumb.
  UnsupportedFormat,   ///< The extension or content is not a format Plumb reads.
  NotABuilding,        ///< The model has no enclosing geometry to prepare.
  InvalidArgument,     ///< A parameter is out of its valid range.
  WriteFailed,         ///< The output could not be written.
  ExternalTool,        ///< A helper process (such as the IFC reader) failed.
  Cancelled,           ///< The user cancelled the operation.
};

/// Short stable name of a code, for logs and JSON ("truncated", "corrupt", ...).
const char* errorCodeName(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, std::string path, const std::string& detail)
      : std::runtime_error(path.empty() ? detail : path + ": " + detail),
        code_(code),
        path_(std::move(path)),
        detail_(detail) {}

  ErrorCode code() const { return code_; }
  /// The file the error is about; empty when it is not about a file.
  const std::string& path() const { return path_; }
  /// What went wrong, without the path.
  const std::string& detail() const { return detail_; }

 private:
  ErrorCode code_;
  std::string path_;
  std::string detail_;
};

}  // namespace plumb
