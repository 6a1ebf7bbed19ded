// The C API's packs (plumb/plumb.h): opened from a file or from memory, verified, with the
// registration model built once.
#include "headset/api/ApiObjects.h"
#include "headset/common/Error.h"

namespace {

using plumb::api::guarded;
using plumb::api::require;

/// The model of `object`'s pack, built as the CLI builds it (RegisterJob).
void buildModel(PlumbPackObject& object) {
  object.model =
      std::make_unique<plumb::RegistrationModel>(object.pack(), object.options, object.file.get());
}

const PlumbPackObject& packOf(PlumbPack pack) {
  require(pack, "the pack");
  return *pack;
}

}  // namespace

extern "C" {

PlumbError plumbPackOpen(const char* path, PlumbPack* pack) {
  return guarded([&] {
    require(path, "the pack's path");
    require(pack, "the pack to open");
    *pack = nullptr;
    auto object = std::make_unique<PlumbPackObject>();
    object->file =
        std::make_unique<plumb::PackFile>(path, plumb::registrationPackLoad(object->options));
    buildModel(*object);
    *pack = object.release();
  });
}

PlumbError plumbPackOpenMemory(const void* bytes, size_t size, const char* label, PlumbPack* pack) {
  return guarded([&] {
    require(bytes, "the pack's bytes");
    require(pack, "the pack to open");
    *pack = nullptr;
    auto object = std::make_unique<PlumbPackObject>();
    object->inMemory = plumb::readPackBytes(static_cast<const std::uint8_t*>(bytes), size,
                                            label != nullptr ? label : "the pack in memory");
    buildModel(*object);
    *pack = object.release();
  });
}

void plumbPackRelease(PlumbPack pack) {
  delete pack;
}

PlumbError plumbPackGetWorkspaceCount(PlumbPack pack, size_t* count) {
  return guarded([&] {
    require(count, "the count");
    *count = packOf(pack).pack().workspaces.size();
  });
}

PlumbError plumbPackGetWorkspaceName(PlumbPack pack, size_t workspace, const char** name) {
  return guarded([&] {
    require(name, "the name");
    const auto& workspaces = packOf(pack).pack().workspaces;
    if (workspace >= workspaces.size())
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                         "workspace " + std::to_string(workspace) + " of a pack of " +
                             std::to_string(workspaces.size()));
    *name = workspaces[workspace].name.c_str();
  });
}

}  // extern "C"
