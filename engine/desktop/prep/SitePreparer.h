#pragma once
// METHOD.md section 1, stage by stage, remembering what each stage made so that a change of
// parameters, or of how probes are grouped into workspaces, recomputes only what it affects:
// - probes (grid, probe spacing, clearance) are kept while those three are unchanged;
// - sight lines are kept while the probes and the visibility parameters are unchanged;
// - the grouping (cheap) is redone on every call;
// - shell rays are cast once per probe and kept per probe (a probe's rays are seeded by its
//   position, so the same probe casts the same rays in whatever workspace it ends up), so a
//   merged or split workspace reuses every ray already cast;
// - levels, normals and features are kept per workspace while its probes and the level
//   parameters are unchanged.
// `prepareSite` (SitePreparation.h) is one call of `prepare` on a fresh preparer.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "desktop/model/Model.h"
#include "desktop/prep/ProbeField.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/prep/SpaceContainment.h"
#include "desktop/prep/VisibilityGraph.h"
#include "desktop/raycast/RayScene.h"

namespace plumb {

/// Stages 1 to 3: probes, sight lines and the workspaces they form.
struct WorkspaceLayout {
  ProbeField probes;
  std::vector<std::uint32_t> standing;         ///< Probe indices a person could stand at.
  std::vector<bool> standingProbe;             ///< Per candidate probe.
  VisibilityGraph visibility;                  ///< Over `standing` (indices into it).
  std::vector<std::int32_t> workspaceOfProbe;  ///< Per candidate probe; -1 when discarded.
  std::int32_t workspaceCount = 0;
};

/// What the last call (layout, prepare, buildWorkspace or splitProbes) reused rather than
/// recomputed.
struct PreparationReuse {
  bool probes = false;
  bool visibility = false;
  std::size_t shellProbesCast = 0;  ///< Probes whose shell rays were cast by the call.
  std::size_t shellProbesReused = 0;
  std::size_t workspacesBuilt = 0;  ///< Workspaces whose levels and features were computed.
  std::size_t workspacesReused = 0;
  double shellSeconds = 0;  ///< Spent casting shell rays.
};

class SitePreparer {
 public:
  /// `model` must outlive the preparer.
  explicit SitePreparer(const Model& model);
  ~SitePreparer();
  SitePreparer(const SitePreparer&) = delete;
  SitePreparer& operator=(const SitePreparer&) = delete;

  /// Stages 1 to 3 (no shells). Throws Error(NotABuilding) when the model encloses no
  /// navigable space, Error(InvalidArgument) for bad parameters, Error(Cancelled).
  const WorkspaceLayout& layout(const PackParameters& parameters, const Progress& progress = {});

  /// The whole pack (METHOD.md section 1).
  SitePreparation prepare(const PackParameters& parameters, const Progress& progress = {});

  /// One workspace from its probes (relative to the model origin): IfcSpace links, name,
  /// shells, levels, normals, features and bounds. `index` numbers an unnamed workspace.
  PackWorkspace buildWorkspace(const std::vector<Vec3f>& probes, const PackParameters& parameters,
                               std::size_t index, const Progress& progress = {});

  /// Splits one workspace's probes in two rooms: its own sight lines are tested and clustered
  /// at rising resolution until two communities appear (the larger first); a space that is
  /// one open room is cut in half across its longest horizontal extent. Throws
  /// Error(InvalidArgument) for fewer than two probes.
  std::array<std::vector<Vec3f>, 2> splitProbes(const std::vector<Vec3f>& probes,
                                                const PackParameters& parameters,
                                                const Progress& progress = {});

  const PreparationReuse& lastReuse() const { return reuse_; }
  const Model& model() const { return model_; }

 private:
  struct ProbeShell;
  struct BuiltWorkspace;
  PackWorkspace buildOne(const std::vector<Vec3f>& probes, const PackParameters& parameters,
                         std::size_t index, const Progress& progress);
  void castMissingShells(const std::vector<Vec3f>& probes, const PackParameters& parameters,
                         const Progress& progress);

  const Model& model_;
  std::unique_ptr<RayScene> scene_;
  std::unique_ptr<SpaceContainment> containment_;
  std::optional<PackParameters> probesMadeWith_, visibilityMadeWith_;
  WorkspaceLayout layout_;
  std::optional<PackParameters> shellsMadeWith_, levelsMadeWith_;
  std::unordered_map<std::uint64_t, ProbeShell> shells_;  ///< By probe position.
  std::map<std::uint64_t, BuiltWorkspace> workspaces_;    ///< By hash of the probe list.
  PreparationReuse reuse_;
  std::vector<StageTime> layoutStages_;
};

}  // namespace plumb
