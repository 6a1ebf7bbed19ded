#pragma once
// Where QR markers go on the model, decided from the pack's own inner-shell points (so a pack
// alone suffices): a marker takes the orientation of the surface it is stuck on (the normals
// of the element's points around it, which face the room), and its centre is put on that
// surface.

#include <string>
#include <vector>

#include "headset/pack/Pack.h"

namespace plumb {

struct MarkerRequest {
  std::string id;
  std::string elementGlobalId;
  Vec3d atBim = Vec3d::Zero();  ///< Near the marker's centre, BIM frame.
  double sizeM = 0.15;
};

/// The first of "<prefix>01", "<prefix>02", ... that no marker of `markers` has.
std::string nextMarkerId(const std::vector<PackMarker>& markers, const std::string& prefix = "M");

/// The marker `request` asks for. Throws Error(InvalidArgument) when the id is taken or the
/// size is under kMinMarkerSizeM, when the element is not in the pack, when none of its points
/// lies within 30 cm of `atBim`, or when the surface there is not flat over the code's square.
PackMarker placeMarker(const Pack& pack, const MarkerRequest& request);

struct AutoMarkerOptions {
  int count = 4;
  double sizeM = 0.15;
  double heightM = 1.5;  ///< Of the code's centre above the workspace's floor.
  std::string idPrefix = "M";
};

/// `options.count` markers on flat walls (vertical surfaces of IfcWall elements, or of any
/// element when the model has no walls), at eye height, spread over the workspaces (one per
/// workspace in turn, each as far as possible from those already placed). Ids continue after
/// the pack's markers ("M01", "M02", ...). Throws Error(InvalidArgument) when no surface is
/// suitable.
std::vector<PackMarker> placeMarkersAutomatically(const Pack& pack,
                                                  const AutoMarkerOptions& options);

}  // namespace plumb
