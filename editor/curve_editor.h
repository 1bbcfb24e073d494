#pragma once
// The curve editor panel: the channel list (node > track > component, with visibility,
// lock and solo toggles, a name filter and "selected node only"), the snapping and
// normalise options, the curve view, and numeric entry for the selected keys.
#include <QWidget>

#include <cstddef>
#include <vector>


class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace kinema::editor {

class CurveView;
class DocumentModel;

class CurveEditor : public QWidget {
    Q_OBJECT
public:
    // Shows the document's current clip and follows its changes.
    explicit CurveEditor(DocumentModel& model, QWidget* parent = nullptr);

    CurveView* view() const { return view_; }
    void setNormalised(bool on);
    QTreeWidget* channelList() const { return list_; }
    // Makes track `track` of the clip shown the list's current row, frames all its keys and
    // selects those at `times` (within 1e-9 s) in every channel of the track; false if the
    // clip has no such track.
    bool showTrack(std::size_t track, const std::vector<double>& times);
    // The track of the list's current row (a track or component row), or -1 (also while a
    // weight curve is shown, which belongs to no track).
    int currentTrack() const;

signals:
    void edited();
    // The list's current row changed (currentTrack() may have).
    void currentTrackChanged();

private:
    void rebuildList();
    void applyFilter();
    void listItemChanged(QTreeWidgetItem* item, int column);
    void showSelectedKey();
    void fieldEdited(int field);

    DocumentModel& model_;
    CurveView* view_ = nullptr;
    QTreeWidget* list_ = nullptr;
    QLineEdit* filter_ = nullptr;
    QCheckBox* selectedNodeOnly_ = nullptr;
    QCheckBox* normalised_ = nullptr;
    QLineEdit* fields_[4] = {};
};

}  // namespace kinema::editor
