#pragma once
// The BCF tests' schema check: every XML document of an archive against the official XSD of
// its version (../shared/data/bcf/2.1 or 3.0), with xmllint.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "TestSupport.h"

namespace plumb::test {

/// Whether xmllint, unzip and the schemas are at hand; says what is missing when not.
inline bool bcfSchemasAvailable(std::string& why) {
  if (sharedData("bcf/3.0").empty() || !std::filesystem::exists(sharedData("bcf/3.0")))
    why = "the BCF schemas (../shared/data/bcf) are not here";
  else if (std::system("command -v xmllint > /dev/null 2>&1") != 0 ||
           std::system("command -v unzip > /dev/null 2>&1") != 0)
    why = "xmllint or unzip is not installed (tools/setup.sh installs them)";
  return why.empty();
}

inline bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

/// The schema of a BCF document by its name; empty when it has none (models, snapshots).
inline std::string bcfSchemaOf(const std::string& name) {
  if (name == "bcf.version") return "version.xsd";
  if (name == "project.bcfp") return "project.xsd";
  if (name == "extensions.xml") return "extensions.xsd";
  if (name == "documents.xml") return "documents.xsd";
  if (endsWith(name, ".bcf")) return "markup.xsd";
  if (endsWith(name, ".bcfv")) return "visinfo.xsd";
  return {};
}

/// Unzips `archive` into `into` and validates each document there against `version`'s schemas
/// ("2.1" or "3.0"); the documents that fail, each with xmllint's first complaint.
inline std::vector<std::string> bcfSchemaFailures(const std::string& archive,
                                                  const std::string& version,
                                                  const std::string& into) {
  std::vector<std::string> failures;
  const std::string schemas = sharedData("bcf/" + version);
  if (std::system(("rm -rf '" + into + "' && mkdir -p '" + into + "' && cd '" + into +
                   "' && unzip -q '" + archive + "'")
                      .c_str()) != 0)
    return {"unzip failed on " + archive};
  for (const auto& entry : std::filesystem::recursive_directory_iterator(into)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = std::filesystem::relative(entry.path(), into).string();
    const std::string schema = bcfSchemaOf(name);
    if (schema.empty()) continue;
    const std::string log = into + ".xmllint";
    const std::string command = "xmllint --noout --schema '" + schemas + "/" + schema + "' '" +
                                entry.path().string() + "' > /dev/null 2>'" + log + "'";
    if (std::system(command.c_str()) != 0) {
      const std::string complaint = readFile(log);
      failures.push_back(name + ": " + complaint.substr(0, complaint.find('\n')));
    }
  }
  return failures;
}

}  // namespace plumb::test

namespace plumb::test {

/// In a 2.1 archive unzipped at `extracted` with an extension schema (extensions.xsd): each
/// markup that fails it, which redefines the official markup.xsd with the values it allows.
inline std::vector<std::string> bcfExtensionFailures(const std::string& extracted) {
  std::vector<std::string> failures;
  if (!std::filesystem::exists(extracted + "/extensions.xsd")) return {"no extensions.xsd"};
  std::filesystem::copy_file(sharedData("bcf/2.1/markup.xsd"), extracted + "/markup.xsd",
                             std::filesystem::copy_options::overwrite_existing);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(extracted)) {
    if (entry.path().filename() != "markup.bcf") continue;
    const std::string command = "xmllint --noout --schema '" + extracted + "/extensions.xsd' '" +
                                entry.path().string() + "' > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) failures.push_back(entry.path().string());
  }
  return failures;
}

}  // namespace plumb::test
