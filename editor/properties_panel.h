#pragma once
// The properties panel: what is selected, editable. The active scene node (name, rest
// translation, rotation as Euler XYZ degrees, scale), the current clip (name, duration,
// fps), the track of the selected key (kind and node shown; name, and the Euler order,
// which changes with the motion kept as Rotation > Change Euler order does) and the curve
// editor's selected key (time, value and slopes in the channel's
// display units, interpolation, tangent mode). Every committed change is one undo step
// through the model's edits; fields follow the document, never the other way round.
#include <QPointer>
#include <QWidget>

#include <cstddef>
#include <optional>

#include "model/edits.h"

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;

namespace kinema::editor {

class CurveView;
class DocumentModel;
class GraphNodeProperties;
class NumberField;

class PropertiesPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(DocumentModel& model, QWidget* parent = nullptr);

    // The view whose selected key the Key section shows (the first key of its selection);
    // not owned, nullptr for none.
    void setKeySource(CurveView* view);

    QGroupBox* nodeGroup() const { return nodeGroup_; }
    QGroupBox* clipGroup() const { return clipGroup_; }
    QGroupBox* keyGroup() const { return keyGroup_; }
    QGroupBox* trackGroup() const { return trackGroup_; }
    // Shown while a graph is the current one.
    GraphNodeProperties* graphNodeGroup() const { return graphNode_; }
    QLabel* trackKind() const { return trackKind_; }
    QLabel* trackNode() const { return trackNode_; }
    QLineEdit* trackName() const { return trackName_; }
    QComboBox* eulerOrder() const { return order_; }
    QLineEdit* nodeName() const { return nodeName_; }
    NumberField* translation(int axis) const { return translation_[axis]; }
    NumberField* rotation(int axis) const { return rotation_[axis]; }  // degrees about X, Y, Z
    NumberField* scale(int axis) const { return scale_[axis]; }
    QLineEdit* clipName() const { return clipName_; }
    NumberField* duration() const { return duration_; }
    NumberField* fps() const { return fps_; }
    QLabel* keyChannel() const { return keyChannel_; }  // which channel's key is shown
    NumberField* keyTime() const { return keyTime_; }
    NumberField* keyValue() const { return keyValue_; }
    NumberField* keyInSlope() const { return keyIn_; }
    NumberField* keyOutSlope() const { return keyOut_; }
    QComboBox* interpolation() const { return interpolation_; }
    QComboBox* tangentMode() const { return tangentMode_; }
    // Why the last change was refused.
    QLabel* status() const { return status_; }

signals:
    void edited(const QString& label);

private:
    // The key the Key section shows: where it is, and the channel's display unit.
    struct ShownKey {
        CurveRef ref;
        std::size_t index = 0;
        std::size_t channel = 0;
        double unit = 1;
        bool quat = false;
    };

    void buildNodeGroup();
    void buildClipGroup();
    void buildKeyGroup();
    void buildTrackGroup();
    void refreshTrack();
    void refresh();
    void refreshNode();
    void refreshClip();
    void refreshKey();
    void editNodeRest(int part, int axis, double value);
    void editKey(int field, double value);
    // Pushes `edit(document)`; an EditError is shown in status() and the fields are reset.
    template <class Edit>
    bool apply(const QString& label, Edit edit);

    DocumentModel& model_;
    QPointer<CurveView> keySource_;
    std::optional<ShownKey> key_;
    QGroupBox* nodeGroup_ = nullptr;
    QGroupBox* clipGroup_ = nullptr;
    QGroupBox* keyGroup_ = nullptr;
    QGroupBox* trackGroup_ = nullptr;
    GraphNodeProperties* graphNode_ = nullptr;
    QLabel* trackKind_ = nullptr;
    QLabel* trackNode_ = nullptr;
    QLineEdit* trackName_ = nullptr;
    QComboBox* order_ = nullptr;
    QLineEdit* nodeName_ = nullptr;
    NumberField* translation_[3] = {};
    NumberField* rotation_[3] = {};
    NumberField* scale_[3] = {};
    QLineEdit* clipName_ = nullptr;
    NumberField* duration_ = nullptr;
    NumberField* fps_ = nullptr;
    QLabel* keyChannel_ = nullptr;
    NumberField* keyTime_ = nullptr;
    NumberField* keyValue_ = nullptr;
    NumberField* keyIn_ = nullptr;
    NumberField* keyOut_ = nullptr;
    QComboBox* interpolation_ = nullptr;
    QComboBox* tangentMode_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace kinema::editor
