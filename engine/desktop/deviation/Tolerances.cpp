#include "desktop/deviation/Tolerances.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

#include "headset/common/Error.h"

namespace plumb {
namespace {

constexpr std::array<double, 5> kSizeSteps = {1, 3, 6, 15, 30};  // Table 1 columns, upper bounds
constexpr std::array<const char*, 6> kSizeNames = {"<=1 m",  "1-3 m",   "3-6 m",
                                                   "6-15 m", "15-30 m", ">30 m"};

std::size_t sizeColumn(double sizeM) {
  std::size_t k = 0;
  while (k < kSizeSteps.size() && sizeM > kSizeSteps[k]) ++k;
  return k;
}

ToleranceRule din18202Rule(const std::string& type, PositionBasis basis,
                           const FlatnessTable& flatness) {
  ToleranceRule r;
  r.type = type;
  r.basis = basis;
  r.flatness = flatness;
  return r;
}

TolerancePreset din18202Preset(const std::string& name, const FlatnessTable& walls) {
  TolerancePreset p;
  p.name = name;
  for (const char* type : {"IfcWall", "IfcColumn", "IfcBeam", "IfcCurtainWall"})
    p.rules.push_back(din18202Rule(type, PositionBasis::Din18202Plan,
                                   std::string(type) == "IfcWall" ? walls : FlatnessTable{}));
  p.rules.push_back(
      din18202Rule("IfcSlab", PositionBasis::Din18202Elevation, din18202FinishedFloors()));
  p.fallback.positionM = 0.02;
  return p;
}

FlatnessTable readFlatness(const nlohmann::json& j, const std::string& path) {
  FlatnessTable t;
  for (const auto& row : j) {
    if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number())
      throw Error(ErrorCode::FileUnreadable, path, "a flatness row must be [spacingM, gapM]");
    t.emplace_back(row[0].get<double>(), row[1].get<double>());
  }
  std::sort(t.begin(), t.end());
  return t;
}

ToleranceRule readRule(const nlohmann::json& j, const std::string& path) {
  ToleranceRule r;
  if (!j.is_object()) throw Error(ErrorCode::FileUnreadable, path, "a rule must be an object");
  r.type = j.value("type", "");
  const std::string basis = j.value("position", "");
  if (basis == "din18202-plan")
    r.basis = PositionBasis::Din18202Plan;
  else if (basis == "din18202-elevation")
    r.basis = PositionBasis::Din18202Elevation;
  else if (!basis.empty())
    throw Error(ErrorCode::FileUnreadable, path,
                "unknown position basis '" + basis + "' (din18202-plan, din18202-elevation)");
  if (j.contains("positionM")) {
    if (!j["positionM"].is_number() || j["positionM"].get<double>() <= 0)
      throw Error(ErrorCode::FileUnreadable, path, "positionM must be a positive number");
    r.positionM = j["positionM"].get<double>();
  }
  if (j.contains("flatness")) r.flatness = readFlatness(j["flatness"], path);
  return r;
}

}  // namespace

double din18202PlanLimitM(double sizeM) {
  constexpr std::array<double, 6> mm = {10, 12, 16, 20, 24, 30};
  return mm[sizeColumn(sizeM)] / 1000.0;
}

double din18202ElevationLimitM(double sizeM) {
  constexpr std::array<double, 6> mm = {10, 16, 16, 20, 30, 30};
  return mm[sizeColumn(sizeM)] / 1000.0;
}

const FlatnessTable& din18202UnfinishedWalls() {
  static const FlatnessTable t = {{0.1, 0.005}, {1, 0.010}, {4, 0.015}, {10, 0.025}, {15, 0.030}};
  return t;
}
const FlatnessTable& din18202FinishedWalls() {
  static const FlatnessTable t = {{0.1, 0.003}, {1, 0.005}, {4, 0.010}, {10, 0.020}, {15, 0.025}};
  return t;
}
const FlatnessTable& din18202FinishedWallsHigh() {
  static const FlatnessTable t = {{0.1, 0.002}, {1, 0.003}, {4, 0.008}, {10, 0.015}, {15, 0.020}};
  return t;
}
const FlatnessTable& din18202FinishedFloors() {
  static const FlatnessTable t = {{0.1, 0.002}, {1, 0.004}, {4, 0.010}, {10, 0.012}, {15, 0.015}};
  return t;
}

double flatnessLimitM(const FlatnessTable& table, double spacingM) {
  if (table.empty()) return 0;
  if (spacingM <= table.front().first) return table.front().second;
  for (std::size_t k = 1; k < table.size(); ++k) {
    if (spacingM > table[k].first) continue;
    const auto& [s0, g0] = table[k - 1];
    const auto& [s1, g1] = table[k];
    return g0 + (g1 - g0) * (spacingM - s0) / (s1 - s0);
  }
  return table.back().second;
}

std::vector<std::string> builtInTolerancePresets() {
  return {"din18202", "din18202-finished", "din18202-high"};
}

TolerancePreset tolerancePreset(const std::string& nameOrPath) {
  if (nameOrPath.empty() || nameOrPath == "din18202")
    return din18202Preset("din18202", din18202UnfinishedWalls());
  if (nameOrPath == "din18202-finished") return din18202Preset(nameOrPath, din18202FinishedWalls());
  if (nameOrPath == "din18202-high") return din18202Preset(nameOrPath, din18202FinishedWallsHigh());
  if (!std::filesystem::is_regular_file(nameOrPath))
    throw Error(ErrorCode::FileNotFound, nameOrPath,
                "no such tolerance preset (built in: din18202, din18202-finished, din18202-high; "
                "or the path of a JSON preset)");
  std::ifstream in(nameOrPath);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw Error(ErrorCode::FileUnreadable, nameOrPath, "not a JSON object");
  TolerancePreset p;
  p.name = j.value("name", std::filesystem::path(nameOrPath).stem().string());
  if (j.contains("rules")) {
    if (!j["rules"].is_array())
      throw Error(ErrorCode::FileUnreadable, nameOrPath, "rules must be an array");
    for (const auto& rule : j["rules"]) p.rules.push_back(readRule(rule, nameOrPath));
  }
  if (j.contains("default")) p.fallback = readRule(j["default"], nameOrPath);
  return p;
}

ElementTolerance toleranceFor(const TolerancePreset& preset, const std::string& ifcType,
                              double nominalSizeM) {
  const ToleranceRule* rule = &preset.fallback;
  for (const ToleranceRule& r : preset.rules)
    if (!r.type.empty() && ifcType.compare(0, r.type.size(), r.type) == 0) {
      rule = &r;
      break;
    }
  ElementTolerance t;
  t.positionBasis = rule->basis;
  t.flatness = rule->flatness;
  const std::string size = kSizeNames[sizeColumn(nominalSizeM)];
  switch (rule->basis) {
    case PositionBasis::Din18202Plan:
      t.positionM = din18202PlanLimitM(nominalSizeM);
      t.basis = "DIN 18202 Table 1, plan, " + size;
      break;
    case PositionBasis::Din18202Elevation:
      t.positionM = din18202ElevationLimitM(nominalSizeM);
      t.basis = "DIN 18202 Table 1, elevation, " + size;
      break;
    case PositionBasis::Fixed:
      t.positionM = rule->positionM;
      t.basis = preset.name + (rule->type.empty() ? std::string(", default") : ", " + rule->type);
      break;
  }
  return t;
}

}  // namespace plumb
