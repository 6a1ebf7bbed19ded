// BCF viewpoints (visinfo) from one version to the other (see BcfConvertParts.h).
// 2.1: Components > ViewSetupHints?, Selection?, Visibility, Coloring > Color > Component;
//      a camera is optional; FieldOfView 45 to 60; Bitmap elements with a Bitmap format.
// 3.0: Components > Selection?, Visibility? > ViewSetupHints?, Coloring > Color > Components >
//      Component; a camera is required, with AspectRatio; Bitmaps > Bitmap with a Format.

#include <algorithm>
#include <cstdio>

#include "report/BcfConvertParts.h"

namespace plumb {
namespace {

using Nodes = std::vector<const XmlNode*>;

QString latin(const char* text) {
  return QLatin1String(text);
}

/// Copies of the components of `list` (Selection, Exceptions, a Color's), kept to the schema:
/// the IfcGuid, and the originating system and tool id when given.
std::vector<XmlNode> componentsOf(const XmlNode* list) {
  std::vector<XmlNode> out;
  if (list == nullptr) return out;
  for (const XmlNode* c : list->childrenNamed(QStringLiteral("Component"))) {
    XmlNode& copy = out.emplace_back(QStringLiteral("Component"));
    if (const QString id = c->attribute(QStringLiteral("IfcGuid")); !id.isEmpty())
      copy.setAttribute(QStringLiteral("IfcGuid"), id);
    for (const char* leaf : {"OriginatingSystem", "AuthoringToolId"})
      if (const XmlNode* n = c->child(latin(leaf)); n != nullptr && !n->text.trimmed().isEmpty())
        copy.add(n->name, n->text.trimmed());
  }
  return out;
}

/// `name` holding `components`, added to `parent` when there are any.
void addList(XmlNode& parent, const char* name, std::vector<XmlNode> components) {
  if (!components.empty()) parent.add(latin(name)).children = std::move(components);
}

XmlNode convertedColouring(const XmlNode& colouring, BcfConvertContext& c) {
  XmlNode out(QStringLiteral("Coloring"));
  for (const XmlNode* colour : colouring.childrenNamed(QStringLiteral("Color"))) {
    // 3.0 wraps a colour's components; some 3.0 writers do not, as 2.1.
    std::vector<XmlNode> components = componentsOf(colour->child(QStringLiteral("Components")));
    for (XmlNode& direct : componentsOf(colour)) components.push_back(std::move(direct));
    if (components.empty()) continue;
    XmlNode& converted = out.add(QStringLiteral("Color"));
    const QString value = colour->attribute(QStringLiteral("Color"));
    converted.setAttribute(QStringLiteral("Color"), c.toV3() ? value : value.toUpper());
    if (c.toV3()) {
      addList(converted, "Components", std::move(components));
    } else {
      converted.children = std::move(components);
    }
  }
  return out;
}

XmlNode convertedComponents(const XmlNode& components, BcfConvertContext& c) {
  XmlNode out(QStringLiteral("Components"));
  const XmlNode* visibility = components.child(QStringLiteral("Visibility"));
  const XmlNode* hints = components.child(QStringLiteral("ViewSetupHints"));  // 2.1's place
  if (hints == nullptr && visibility != nullptr)
    hints = visibility->child(QStringLiteral("ViewSetupHints"));  // 3.0's
  if (!c.toV3() && hints != nullptr) out.children.push_back(*hints);
  addList(out, "Selection", componentsOf(components.child(QStringLiteral("Selection"))));
  XmlNode& shown = out.add(QStringLiteral("Visibility"));
  if (visibility != nullptr) {
    shown.attributes = visibility->attributes;
  } else {
    // 3.0 may leave Visibility out; 2.1 asks for it. Nothing said: everything is shown.
    shown.setAttribute(QStringLiteral("DefaultVisibility"), QStringLiteral("true"));
  }
  if (c.toV3() && hints != nullptr) shown.children.push_back(*hints);
  if (visibility != nullptr)
    addList(shown, "Exceptions", componentsOf(visibility->child(QStringLiteral("Exceptions"))));
  if (const XmlNode* colouring = components.child(QStringLiteral("Coloring"))) {
    XmlNode converted = convertedColouring(*colouring, c);
    if (converted.children.empty()) return out;
    if (c.toV3() && c.colouring == Bcf3Colouring::SelectionOnly) {
      c.note(
          "3.0 viewpoints are written without their colours (the elements stay selected): "
          "the web readers many trackers are built on fail on 3.0's colours");
      return out;
    }
    out.children.push_back(std::move(converted));
  }
  return out;
}

QString number(double value) {
  return QString::number(value, 'g', 12);
}

XmlNode convertedCamera(const XmlNode& camera, double aspectRatio, BcfConvertContext& c) {
  XmlNode out(camera.name);
  for (const char* vector : {"CameraViewPoint", "CameraDirection", "CameraUpVector"})
    if (const XmlNode* v = camera.child(latin(vector))) out.children.push_back(*v);
  const bool perspective = camera.name == QLatin1String("PerspectiveCamera");
  const char* scalar = perspective ? "FieldOfView" : "ViewToWorldScale";
  QString value = camera.childText(latin(scalar)).trimmed();
  if (const double given = value.toDouble();
      perspective && !c.toV3() && (given < 45 || given > 60)) {
    const double clamped = std::clamp(given, 45.0, 60.0);
    char text[160];
    std::snprintf(text, sizeof text,
                  "a field of view of %.4g degrees is %.4g in 2.1, which allows 45 to 60", given,
                  clamped);
    c.note(text);
    value = number(clamped);
  }
  out.add(latin(scalar), value);
  if (c.toV3()) {
    const XmlNode* given = camera.child(QStringLiteral("AspectRatio"));
    out.add(QStringLiteral("AspectRatio"), given != nullptr ? given->text : number(aspectRatio));
  }
  return out;
}

// 2.1: Bitmap* (Bitmap = PNG|JPG, ...); 3.0: Bitmaps > Bitmap (Format = png|jpg, ...).
void addBitmaps(const XmlNode& visualization, XmlNode& out, BcfConvertContext& c) {
  Nodes bitmaps = visualization.childrenNamed(QStringLiteral("Bitmap"));
  if (const XmlNode* list = visualization.child(QStringLiteral("Bitmaps")))
    bitmaps = list->childrenNamed(QStringLiteral("Bitmap"));
  XmlNode* into = &out;
  if (c.toV3() && !bitmaps.empty()) into = &out.add(QStringLiteral("Bitmaps"));
  for (const XmlNode* b : bitmaps) {
    XmlNode& converted = into->add(QStringLiteral("Bitmap"));
    const QString format =
        (c.toV3() ? b->childText(QStringLiteral("Bitmap")) : b->childText(QStringLiteral("Format")))
            .trimmed();
    converted.add(c.toV3() ? QStringLiteral("Format") : QStringLiteral("Bitmap"),
                  c.toV3() ? format.toLower() : format.toUpper());
    for (const char* part : {"Reference", "Location", "Normal", "Up", "Height"})
      if (const XmlNode* n = b->child(latin(part))) converted.children.push_back(*n);
  }
}

}  // namespace

std::optional<XmlNode> convertedViewpoint(const XmlNode& visualization, double aspectRatio,
                                          BcfConvertContext& c) {
  XmlNode out(visualization.name);
  out.attributes = visualization.attributes;
  if (const XmlNode* components = visualization.child(QStringLiteral("Components")))
    out.children.push_back(convertedComponents(*components, c));
  bool camera = false;
  for (const char* kind : {"OrthogonalCamera", "PerspectiveCamera"})
    if (const XmlNode* cam = visualization.child(latin(kind)); cam != nullptr && !camera) {
      out.children.push_back(convertedCamera(*cam, aspectRatio, c));
      camera = true;
    }
  if (!camera && c.toV3()) return std::nullopt;
  if (const XmlNode* lines = visualization.child(QStringLiteral("Lines"));
      lines != nullptr && lines->child(QStringLiteral("Line")) != nullptr)
    out.children.push_back(*lines);  // 2.1 asks a Lines for a Line
  if (const XmlNode* planes = visualization.child(QStringLiteral("ClippingPlanes")))
    out.children.push_back(*planes);
  addBitmaps(visualization, out, c);
  return out;
}

}  // namespace plumb
