#pragma once
// The parts of Plumb Studio's window that its work classes (WorkspaceWork, ReviewWork,
// DeviceWork) act on. The window makes them and wires them together; the work classes own
// none of them.

class QLabel;
class QUndoStack;
class QWidget;

namespace plumb::studio {

class Dialogs;
class DevicesPanel;
class ModelTreePanel;
class PackPanel;
class ReviewPanel;
class SceneView;
class SiteDocument;
class TaskRunner;
class TopicsPanel;

struct StudioParts {
  QWidget* window = nullptr;  ///< The dialogs' parent.
  Dialogs* dialogs = nullptr;
  TaskRunner* tasks = nullptr;
  SiteDocument* document = nullptr;
  SceneView* scene = nullptr;
  ModelTreePanel* tree = nullptr;
  PackPanel* pack = nullptr;
  ReviewPanel* review = nullptr;
  DevicesPanel* devices = nullptr;
  TopicsPanel* topics = nullptr;
  QLabel* status = nullptr;  ///< The status bar's text.
  QUndoStack* undo = nullptr;
};

}  // namespace plumb::studio
