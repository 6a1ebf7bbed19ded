#include "service/PortalUpload.h"

#include <cerrno>
#include <fstream>

#include "service/PortalAnswers.h"

namespace plumb::service {
namespace fs = std::filesystem;

namespace {

std::uint64_t folderBytes(const fs::path& folder) {
  std::uint64_t total = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) total += it->file_size(ec);
  }
  return total;
}

bool storageFullError() {
  return errno == ENOSPC || errno == EDQUOT;
}

}  // namespace

UploadQuota::UploadQuota(fs::path localState, std::uint64_t quotaBytes)
    : localState_(std::move(localState)), quotaBytes_(quotaBytes) {}

bool UploadQuota::reserve(std::uint64_t bytes, std::uint64_t& reserved, std::uint64_t& free) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t taken = folderBytes(localState_) + reservedBytes_;
  free = quotaBytes_ > taken ? quotaBytes_ - taken : 0;
  reserved = bytes == 0 ? free : bytes;
  if (reserved > free) return false;
  reservedBytes_ += reserved;
  return true;
}

void UploadQuota::release(std::uint64_t reserved, const std::function<void()>& place) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (place) place();
  reservedBytes_ -= std::min(reserved, reservedBytes_);
}

struct UploadReceiver::Part {
  fs::path temporary, target;
  std::ofstream out;
};

UploadReceiver::UploadReceiver(UploadPlan plan, UploadQuota& quota, std::mutex& placing)
    : plan_(std::move(plan)),
      quota_(quota),
      placing_(placing),
      reader_(
          plan_.boundary, [this](const MultipartPart& part) { return beginPart(part); },
          [this](const char* data, std::size_t size) { return write(data, size); }) {}

UploadReceiver::~UploadReceiver() {
  std::error_code ec;
  for (auto& part : parts_) {
    part->out.close();
    fs::remove(part->temporary, ec);
  }
  if (!released_) quota_.release(plan_.reservedBytes);
}

bool UploadReceiver::beginPart(const MultipartPart& header) {
  const UploadTarget target = plan_.target(header.filename);
  if (!target.refusal.empty()) {
    refused_ = target.refusal;
    refusedStatus_ = target.status;
    return false;
  }
  auto part = std::make_unique<Part>();
  part->target = target.path;
  part->temporary = plan_.temporaryFolder / ("upload-" + randomHex(8));
  part->out.open(part->temporary, std::ios::binary | std::ios::trunc);
  if (!part->out) {
    storageFull_ = storageFullError();
    refused_ = "cannot store the upload";
    return false;
  }
  parts_.push_back(std::move(part));
  return true;
}

bool UploadReceiver::write(const char* data, std::size_t size) {
  if (parts_.empty()) return false;
  written_ += size;
  if (written_ > plan_.limitBytes) {
    overQuota_ = true;
    return false;
  }
  parts_.back()->out.write(data, std::streamsize(size));
  if (!parts_.back()->out) noteWriteError();
  return bool(parts_.back()->out);
}

void UploadReceiver::noteWriteError() {
  storageFull_ = storageFull_ || storageFullError();
}

bool UploadReceiver::consume(const char* data, std::size_t size) {
  return reader_.consume(data, size);
}

// Flushes and closes every part's file; whether all of them were written whole.
bool UploadReceiver::closeParts() {
  bool whole = true;
  for (auto& part : parts_) {
    part->out.flush();
    if (!part->out) noteWriteError();
    whole = whole && bool(part->out);
    part->out.close();
  }
  return whole;
}

// Puts every part in place (under `placing`, with the quota's reservation ended at the same
// time); whether all of them are.
bool UploadReceiver::placeParts() {
  bool placed = true;
  quota_.release(plan_.reservedBytes, [&] {
    std::lock_guard<std::mutex> lock(placing_);
    std::error_code ec;
    for (auto& part : parts_) {
      fs::rename(part->temporary, part->target, ec);
      placed = placed && !ec;
    }
  });
  released_ = true;
  return placed;
}

HttpResponse UploadReceiver::finish(bool complete) {
  const bool whole = closeParts();
  if (complete && reader_.complete() && !parts_.empty() && whole && placeParts()) {
    HttpResponse ok;
    if (plan_.stored) plan_.stored();
    return ok;
  }
  return refusal(complete);
}

HttpResponse UploadReceiver::refusal(bool complete) const {
  if (storageFull_) return refusalAndClose(507, "device storage full; nothing was stored");
  if (!refused_.empty()) return refusalAndClose(refusedStatus_, refused_);
  if (overQuota_)
    return refusalAndClose(413, "the upload exceeds the storage quota (" +
                                    std::to_string(plan_.limitBytes) + " bytes free)");
  if (!reader_.error().empty())
    return refusalAndClose(400,
                           "the body is not multipart/form-data as it says: " + reader_.error());
  if (complete && reader_.complete() && parts_.empty())
    return refusalAndClose(400, "the body holds no file");
  return refusalAndClose(400, "the upload was incomplete; nothing was stored");
}

}  // namespace plumb::service
