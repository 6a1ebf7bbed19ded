#pragma once
// A building model as Plumb sees it: a triangle soup in the BIM frame where every triangle keeps
// the BIM element it came from, plus IfcSpace volumes as room metadata (never scanned).
//
// Frame: the model's own world frame, metres, Z up, not re-centred. Vertices are stored as float
// relative to `origin` (double), so BIM = origin + vertex; origin is zero unless the coordinates
// are too large for float precision.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "headset/geometry/PointCloud.h"
#include "headset/geometry/TriangleMesh.h"

namespace plumb {

struct ModelElement {
  std::string globalId;  ///< IFC GlobalId, or a stable synthetic id for non-IFC formats.
  std::string type;      ///< IFC entity type ("IfcWall"); empty when the format has none.
  std::string name;
  std::string storey;  ///< Name of the containing storey; empty when unknown.
};

struct ModelSpace {
  std::string globalId;
  std::string name;      ///< IfcSpace Name ("A102").
  std::string longName;  ///< IfcSpace LongName ("Kitchen").
  std::string storey;
  double volumeM3 = -1;  ///< From the model's quantities, or -1 when it has none.
  TriangleMesh mesh;     ///< Closed boundary of the space, for containment tests (from origin).
};

struct Model {
  std::string path;    ///< The file it was read from.
  std::string format;  ///< "ifc", "gltf", "dae", "gazebo-world", ...
  std::string schema;  ///< "IFC2X3", "IFC4", ... for IFC; empty otherwise.
  std::string sha256;  ///< Hex SHA-256 of the file.
  Vec3d origin = Vec3d::Zero();
  TriangleMesh mesh;                           ///< Everything that can be scanned.
  std::vector<std::uint32_t> triangleElement;  ///< Element index per triangle of `mesh`.
  std::vector<ModelElement> elements;
  std::vector<ModelSpace> spaces;
  std::vector<std::string> warnings;  ///< What the reader skipped or repaired, for the user.
};

/// Accumulates geometry in double precision and produces a Model whose origin keeps float
/// precision (see Model). Importers and the synthetic generator use it.
class ModelBuilder {
 public:
  /// Adds an element and returns its index.
  std::uint32_t addElement(ModelElement element);
  /// Adds triangles of element `element`; `indices` holds 3 per triangle into `vertices`
  /// (BIM frame, metres). Degenerate triangles are dropped.
  void addTriangles(std::uint32_t element, const std::vector<Vec3d>& vertices,
                    const std::vector<std::uint32_t>& indices);
  /// Adds an IfcSpace with its boundary mesh in the BIM frame.
  void addSpace(ModelSpace space, const std::vector<Vec3d>& vertices,
                const std::vector<std::uint32_t>& indices);

  /// Chooses the origin and converts to float. Elements without triangles are kept (they may be
  /// referenced by name) but have no geometry.
  Model build(std::string path, std::string format);

 private:
  struct PendingSpace {
    ModelSpace space;
    std::vector<Vec3d> vertices;
    std::vector<std::uint32_t> indices;
  };
  std::vector<ModelElement> elements_;
  std::vector<Vec3d> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<std::uint32_t> triangleElement_;
  std::vector<PendingSpace> spaces_;
};

/// Axis-aligned bounds of the scannable geometry, relative to the origin.
void meshBounds(const TriangleMesh& mesh, Vec3f& lo, Vec3f& hi);

/// Per element of `model`, the bounds of its triangles' vertices (relative to the origin;
/// empty for an element with no triangles).
std::vector<Eigen::AlignedBox3f> elementBounds(const Model& model);

}  // namespace plumb
