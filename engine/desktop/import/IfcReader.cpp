#include "desktop/import/IfcReader.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "headset/common/Error.h"

extern char** environ;

namespace plumb {
namespace {

namespace fs = std::filesystem;

fs::path exporterDir() {
  if (const char* env = std::getenv("PLUMB_IFC_EXPORTER_DIR")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "plumb" / "ifc";
    if (fs::exists(installed / "ifc-export.mjs")) return installed;
  }
  return PLUMB_SOURCE_IFC_EXPORTER_DIR;
}

std::string readWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Runs `node script input output`, returning its exit status; stderr goes to `errorFile`.
int runExporter(const fs::path& script, const std::string& input, const fs::path& output,
                const fs::path& errorFile) {
  const char* nodeEnv = std::getenv("PLUMB_NODE");
  const std::string node = nodeEnv != nullptr ? nodeEnv : "node";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, errorFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  std::vector<std::string> args = {node, script.string(), input, output.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, node.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

class ExportParser {
 public:
  ExportParser(const std::string& bytes, std::string label)
      : bytes_(bytes), label_(std::move(label)) {}

  template <class T>
  T read() {
    if (bytes_.size() - at_ < sizeof(T)) fail("truncated exporter output");
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  const char* take(std::size_t n) {
    if (bytes_.size() - at_ < n) fail("truncated exporter output");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(ErrorCode::ExternalTool, label_, why);
  }

 private:
  const std::string& bytes_;
  std::string label_;
  std::size_t at_ = 0;
};

std::string stringField(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

Model readIfcExport(const std::string& exportPath, const std::string& sourcePath) {
  const std::string bytes = readWhole(exportPath);
  ExportParser in(bytes, sourcePath);
  if (std::memcmp(in.take(8), "PLMIFC01", 8) != 0) in.fail("unexpected exporter output");
  const std::uint32_t jsonSize = in.read<std::uint32_t>();
  const nlohmann::json meta =
      nlohmann::json::parse(std::string(in.take(jsonSize), jsonSize), nullptr, false);
  if (meta.is_discarded() || !meta.contains("elements") || !meta["elements"].is_array())
    in.fail("exporter metadata is not valid");

  ModelBuilder builder;
  struct Slot {
    bool isSpace = false;
    std::uint32_t elementIndex = 0;
    ModelSpace space;
    std::vector<Vec3d> vertices;
    std::vector<std::uint32_t> indices;
  };
  std::vector<Slot> slots;
  for (const nlohmann::json& e : meta["elements"]) {
    Slot slot;
    slot.isSpace = e.value("isSpace", false);
    if (slot.isSpace) {
      slot.space.globalId = stringField(e, "globalId");
      slot.space.name = stringField(e, "name");
      slot.space.longName = stringField(e, "longName");
      slot.space.storey = stringField(e, "storey");
      slot.space.volumeM3 = e.value("volumeM3", -1.0);
    } else {
      slot.elementIndex = builder.addElement({stringField(e, "globalId"), stringField(e, "type"),
                                              stringField(e, "name"), stringField(e, "storey")});
    }
    slots.push_back(std::move(slot));
  }
  const std::uint32_t meshCount = in.read<std::uint32_t>();
  for (std::uint32_t m = 0; m < meshCount; ++m) {
    const std::uint32_t element = in.read<std::uint32_t>();
    const std::uint32_t vertexCount = in.read<std::uint32_t>();
    const std::uint32_t triangleCount = in.read<std::uint32_t>();
    if (element >= slots.size()) in.fail("exporter mesh refers to an unknown element");
    Slot& slot = slots[element];
    const auto base = std::uint32_t(slot.vertices.size());
    const char* v = in.take(std::size_t(vertexCount) * 24);
    for (std::uint32_t i = 0; i < vertexCount; ++i) {
      double xyz[3];
      std::memcpy(xyz, v + 24 * i, 24);
      slot.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    const char* t = in.take(std::size_t(triangleCount) * 12);
    for (std::uint32_t i = 0; i < triangleCount * 3; ++i) {
      std::uint32_t index;
      std::memcpy(&index, t + 4 * i, 4);
      if (index >= vertexCount) in.fail("exporter triangle index out of range");
      slot.indices.push_back(base + index);
    }
  }
  for (Slot& slot : slots) {
    if (slot.isSpace) {
      if (!slot.indices.empty())
        builder.addSpace(std::move(slot.space), slot.vertices, slot.indices);
    } else {
      builder.addTriangles(slot.elementIndex, slot.vertices, slot.indices);
    }
  }
  Model model = builder.build(sourcePath, "ifc");
  model.schema = stringField(meta, "schema");
  const int skipped = meta.value("skippedGeometries", 0);
  if (skipped > 0)
    model.warnings.push_back(std::to_string(skipped) + " IFC geometries could not be built");
  return model;
}

Model readIfc(const std::string& path, const Progress& progress) {
  const fs::path script = exporterDir() / "ifc-export.mjs";
  if (!fs::exists(script))
    throw Error(ErrorCode::ExternalTool, path,
                "the IFC reader is not installed (missing " + script.filename().string() +
                    "; run the set-up script)");
  char tmpl[] = "/tmp/plumb-ifc-XXXXXX";
  if (mkdtemp(tmpl) == nullptr)
    throw Error(ErrorCode::WriteFailed, path, "cannot create a temporary folder");
  const fs::path work(tmpl);
  const fs::path output = work / "model.bin";
  const fs::path errors = work / "stderr.txt";
  progress.update("reading IFC (web-ifc)", 0.1);
  const int status = runExporter(script, fs::absolute(path).string(), output, errors);
  std::string message = readWhole(errors);
  std::error_code ec;
  if (status != 0) {
    fs::remove_all(work, ec);
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
      message.pop_back();
    if (status == -1)
      throw Error(ErrorCode::ExternalTool, path, "cannot run Node.js for the IFC reader");
    if (message.empty())
      message = "the IFC reader failed (exit status " + std::to_string(status) + ")";
    const std::size_t lastLine = message.rfind('\n');
    if (lastLine != std::string::npos) message = message.substr(lastLine + 1);
    throw Error(ErrorCode::FileUnreadable, path, message);
  }
  Model model = readIfcExport(output.string(), path);
  fs::remove_all(work, ec);
  return model;
}

}  // namespace plumb
