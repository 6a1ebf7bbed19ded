#pragma once
// An upload into LocalState through the Device Portal (POST /api/filesystem/apps/file): a
// multipart body whose parts are files, each streamed to a temporary file outside LocalState
// and put in place, all of them together, only when the whole body has arrived and every
// part was written. What an upload leaves behind when it is refused or cut is removed.
//
// UploadQuota shares LocalState's storage quota between uploads under way: each reserves what
// it may write before it starts, so that two at once cannot both take the same free space.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "service/HttpServer.h"
#include "service/MultipartReader.h"

namespace plumb::service {

class UploadQuota {
 public:
  UploadQuota(std::filesystem::path localState, std::uint64_t quotaBytes);
  /// Reserves `bytes` (0: all that is free) when that many are free; `free` is what was free.
  bool reserve(std::uint64_t bytes, std::uint64_t& reserved, std::uint64_t& free);
  /// Ends a reservation after `place` has put its files in LocalState (or when nothing was).
  void release(std::uint64_t reserved, const std::function<void()>& place = {});

 private:
  std::filesystem::path localState_;
  std::uint64_t quotaBytes_;
  std::mutex mutex_;
  std::uint64_t reservedBytes_ = 0;
};

/// Where a part named `filename` goes: its path, or the refusal (reason and status).
struct UploadTarget {
  std::filesystem::path path;
  std::string refusal;
  int status = 403;
};

struct UploadPlan {
  std::string boundary;
  std::filesystem::path temporaryFolder;  ///< Outside LocalState, on the same disk.
  std::uint64_t limitBytes = 0;           ///< Most the parts may hold together.
  std::uint64_t reservedBytes = 0;        ///< Held in `quota` until the upload ends.
  std::function<UploadTarget(const std::string& filename)> target;
  std::function<void()> stored;  ///< Called once the files are in place.
};

class UploadReceiver : public HttpBodyReader {
 public:
  UploadReceiver(UploadPlan plan, UploadQuota& quota, std::mutex& placing);
  ~UploadReceiver() override;
  UploadReceiver(const UploadReceiver&) = delete;
  UploadReceiver& operator=(const UploadReceiver&) = delete;

  bool consume(const char* data, std::size_t size) override;
  HttpResponse finish(bool complete) override;

 private:
  struct Part;
  bool beginPart(const MultipartPart& header);
  bool write(const char* data, std::size_t size);
  bool closeParts();
  bool placeParts();
  HttpResponse refusal(bool complete) const;
  void noteWriteError();

  UploadPlan plan_;
  UploadQuota& quota_;
  std::mutex& placing_;
  MultipartReader reader_;
  std::vector<std::unique_ptr<Part>> parts_;
  std::uint64_t written_ = 0;
  std::string refused_;
  int refusedStatus_ = 403;
  bool storageFull_ = false;  // the device's storage, not the quota
  bool overQuota_ = false;
  bool released_ = false;
};

}  // namespace plumb::service
