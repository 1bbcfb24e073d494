#include "editor/properties_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include <algorithm>
#include <numbers>

#include "editor/channels.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/graph_node_properties.h"
#include "editor/number_field.h"
#include "editor/outliner_edits.h"
#include "editor/subdivision_properties.h"
#include "model/repair_plan.h"
#include "model/rotation.h"

namespace kinema::editor {

namespace {

constexpr double kDegrees = 180 / std::numbers::pi;
enum KeyField { kTime, kValue, kIn, kOut };
enum RestPart { kTranslation, kRotation, kScale };

QString qs(const std::string& s) { return QString::fromStdString(s); }

QWidget* row3(QWidget* parent, NumberField* (&fields)[3])
{
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    for (NumberField*& f : fields) {
        f = new NumberField(row);
        layout->addWidget(f);
    }
    return row;
}

bool stillThere(const Document& doc, const Channel& channel)
{
    const CurveRef& r = channel.ref;
    if (channel.sampled) return false;  // a graph's output: no keys
    if (r.isWeightCurve()) {
        // A crossfade's weight curve (DocumentModel::weightCurve): its graph and node.
        try {
            curveAt(doc, r);
            return true;
        } catch (const EditError&) {
            return false;
        }
    }
    if (r.clip >= doc.clips.size() || doc.clips[r.clip]->id != channel.clip) return false;
    const Clip& clip = *doc.clips[r.clip];
    if (r.track >= clip.tracks.size() || clip.tracks[r.track]->id != channel.track) return false;
    const Track& track = *clip.tracks[r.track];
    return channel.quat ? track.kind == TrackKind::QuatRotation && r.curve < 4 : r.curve < track.curves.size();
}

const Node* findNode(const Document& doc, NodeId id)
{
    const int i = doc.scene->indexOf(id);
    return i < 0 ? nullptr : &doc.scene->nodes[static_cast<std::size_t>(i)];
}

}  // namespace

PropertiesPanel::PropertiesPanel(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    buildNodeGroup();
    buildClipGroup();
    buildTrackGroup();
    buildKeyGroup();
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(nodeGroup_);
    auto* subdivision = new SubdivisionProperties(model_, this);  // the active node's mesh
    connect(subdivision, &SubdivisionProperties::edited, this, &PropertiesPanel::edited);
    layout->addWidget(subdivision);
    layout->addWidget(clipGroup_);
    graphNode_ = new GraphNodeProperties(model_, this);
    connect(graphNode_, &GraphNodeProperties::edited, this, &PropertiesPanel::edited);
    layout->addWidget(graphNode_);
    layout->addWidget(trackGroup_);
    layout->addWidget(keyGroup_);
    layout->addWidget(status_);
    layout->addStretch();
    connect(&model_, &DocumentModel::documentReset, this, &PropertiesPanel::refresh);
    connect(&model_, &DocumentModel::documentChanged, this, &PropertiesPanel::refresh);
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, &PropertiesPanel::refreshNode);
    connect(&model_, &DocumentModel::currentClipChanged, this, &PropertiesPanel::refreshClip);
    refresh();
}

void PropertiesPanel::buildNodeGroup()
{
    nodeGroup_ = new QGroupBox(tr("Node"), this);
    auto* form = new QFormLayout(nodeGroup_);
    nodeName_ = new QLineEdit(nodeGroup_);
    form->addRow(tr("Name"), nodeName_);
    form->addRow(tr("Translation"), row3(nodeGroup_, translation_));
    form->addRow(tr("Rotation (XYZ °)"), row3(nodeGroup_, rotation_));
    form->addRow(tr("Scale"), row3(nodeGroup_, scale_));
    connect(nodeName_, &QLineEdit::editingFinished, this, [this] {
        nodeName_->setModified(false);  // committed: from now on the field shows the document
        const Node* node = findNode(model_.document(), model_.activeNode());
        const std::string name = nodeName_->text().toStdString();
        if (!node || node->name == name) return;
        const NodeId id = node->id;
        apply(tr("Rename node \"%1\"").arg(qs(node->name)), [&](Document d) { return setNodeName(std::move(d), id, name); });
    });
    for (int axis = 0; axis < 3; ++axis) {
        connect(translation_[axis], &NumberField::edited, this, [this, axis](double v) { editNodeRest(kTranslation, axis, v); });
        connect(rotation_[axis], &NumberField::edited, this, [this, axis](double v) { editNodeRest(kRotation, axis, v); });
        connect(scale_[axis], &NumberField::edited, this, [this, axis](double v) { editNodeRest(kScale, axis, v); });
    }
}

void PropertiesPanel::buildClipGroup()
{
    clipGroup_ = new QGroupBox(tr("Clip"), this);
    auto* form = new QFormLayout(clipGroup_);
    clipName_ = new QLineEdit(clipGroup_);
    duration_ = new NumberField(clipGroup_);
    fps_ = new NumberField(clipGroup_);
    form->addRow(tr("Name"), clipName_);
    form->addRow(tr("Duration (s)"), duration_);
    form->addRow(tr("Frames per second"), fps_);
    connect(clipName_, &QLineEdit::editingFinished, this, [this] {
        clipName_->setModified(false);
        const Clip* clip = model_.clip();
        const std::string name = clipName_->text().toStdString();
        if (!clip || clip->name == name) return;
        const ClipId id = clip->id;
        apply(tr("Rename clip \"%1\" to \"%2\"").arg(qs(clip->name), clipName_->text()),
              [&](Document d) { return renameClipAndUses(std::move(d), id, name); });
    });
    connect(duration_, &NumberField::edited, this, [this](double v) {
        const int clip = model_.currentClipIndex();
        if (clip < 0) return;
        apply(tr("Set clip duration"), [&](Document d) { return setClipDuration(std::move(d), static_cast<std::size_t>(clip), v); });
    });
    connect(fps_, &NumberField::edited, this, [this](double v) {
        const int clip = model_.currentClipIndex();
        if (clip < 0) return;
        apply(tr("Set clip fps"), [&](Document d) { return setClipFps(std::move(d), static_cast<std::size_t>(clip), v); });
    });
}

void PropertiesPanel::buildTrackGroup()
{
    trackGroup_ = new QGroupBox(tr("Track"), this);
    auto* form = new QFormLayout(trackGroup_);
    trackKind_ = new QLabel(trackGroup_);
    trackNode_ = new QLabel(trackGroup_);
    trackName_ = new QLineEdit(trackGroup_);
    trackName_->setPlaceholderText(tr("node · property"));
    order_ = new QComboBox(trackGroup_);
    for (EulerOrder o : kAllEulerOrders) order_->addItem(qs(std::string(toString(o))));
    order_->setToolTip(tr("Another order with the same rotations (Rotation > Change Euler order); the report is in the status bar"));
    form->addRow(tr("Kind"), trackKind_);
    form->addRow(tr("Node"), trackNode_);
    form->addRow(tr("Name"), trackName_);
    form->addRow(tr("Euler order"), order_);
    connect(trackName_, &QLineEdit::editingFinished, this, [this] {
        if (!key_ || key_->ref.isWeightCurve() || !trackName_->isModified()) return;
        trackName_->setModified(false);
        const TrackRef ref{key_->ref.clip, key_->ref.track};
        const std::string name = trackName_->text().trimmed().toStdString();
        if (trackAt(model_.document(), ref).name == name) return;
        apply(tr("Rename track"), [&](Document d) { return renameTrack(std::move(d), ref, name); });
    });
    connect(order_, &QComboBox::activated, this, [this](int i) {
        if (!key_ || key_->ref.isWeightCurve()) return;
        const TrackRef ref{key_->ref.clip, key_->ref.track};
        const EulerOrder order = kAllEulerOrders[static_cast<std::size_t>(i)];
        if (trackAt(model_.document(), ref).order == order) return;
        RepairOptions o;
        o.tracks = {ref};
        const std::string label = "Change Euler order " + std::string(toString(order));
        apply(qs(label), [&](Document d) { return runRepairOperation("change-order", std::move(d), o, order).doc; });
    });
}

void PropertiesPanel::refreshTrack()
{
    const Document& doc = model_.document();
    // A weight curve belongs to a crossfade, not a track.
    const Track* track = key_ && !key_->ref.isWeightCurve() ? &trackAt(doc, {key_->ref.clip, key_->ref.track}) : nullptr;
    trackGroup_->setEnabled(track != nullptr);
    order_->setEnabled(track && track->kind == TrackKind::EulerRotation);
    if (!track) {
        trackKind_->clear();
        trackNode_->clear();
        trackName_->clear();
        return;
    }
    trackKind_->setText(qs(std::string(toString(track->kind))));
    const int node = doc.scene->indexOf(track->node);
    trackNode_->setText(node >= 0 ? qs(doc.scene->nodes[static_cast<std::size_t>(node)].name) : tr("(missing node)"));
    if (!trackName_->isModified()) trackName_->setText(qs(track->name));
    const auto& orders = kAllEulerOrders;
    order_->setCurrentIndex(static_cast<int>(std::find(orders.begin(), orders.end(), track->order) - orders.begin()));
}

void PropertiesPanel::buildKeyGroup()
{
    keyGroup_ = new QGroupBox(tr("Key"), this);
    auto* form = new QFormLayout(keyGroup_);
    keyChannel_ = new QLabel(keyGroup_);
    keyTime_ = new NumberField(keyGroup_);
    keyValue_ = new NumberField(keyGroup_);
    keyIn_ = new NumberField(keyGroup_);
    keyOut_ = new NumberField(keyGroup_);
    interpolation_ = new QComboBox(keyGroup_);
    interpolation_->addItems({tr("Constant"), tr("Linear"), tr("Cubic")});  // Interpolation's order
    tangentMode_ = new QComboBox(keyGroup_);
    tangentMode_->addItems({tr("Auto"), tr("Auto clamped"), tr("Flat"), tr("Linear"), tr("Free"), tr("Broken")});
    form->addRow(tr("Channel"), keyChannel_);
    form->addRow(tr("Time (s)"), keyTime_);
    form->addRow(tr("Value"), keyValue_);
    form->addRow(tr("In slope (/s)"), keyIn_);
    form->addRow(tr("Out slope (/s)"), keyOut_);
    form->addRow(tr("Interpolation"), interpolation_);
    form->addRow(tr("Tangents"), tangentMode_);
    connect(keyTime_, &NumberField::edited, this, [this](double v) { editKey(kTime, v); });
    connect(keyValue_, &NumberField::edited, this, [this](double v) { editKey(kValue, v); });
    connect(keyIn_, &NumberField::edited, this, [this](double v) { editKey(kIn, v); });
    connect(keyOut_, &NumberField::edited, this, [this](double v) { editKey(kOut, v); });
    // `activated` is the user's choice only; setCurrentIndex from refresh() does not emit it.
    connect(interpolation_, &QComboBox::activated, this, [this](int i) {
        if (!key_ || key_->quat) return;
        const ShownKey k = *key_;
        apply(tr("Set interpolation"), [&](Document d) {
            return setInterpolation(std::move(d), k.ref, k.index, static_cast<Interpolation>(i));
        });
    });
    connect(tangentMode_, &QComboBox::activated, this, [this](int i) {
        if (!key_ || key_->quat) return;
        const ShownKey k = *key_;
        apply(tr("Set tangent mode"), [&](Document d) {
            return setTangentMode(std::move(d), k.ref, k.index, static_cast<TangentMode>(i));
        });
    });
}

void PropertiesPanel::setKeySource(CurveView* view)
{
    if (keySource_) disconnect(keySource_, nullptr, this, nullptr);
    keySource_ = view;
    if (view) {
        connect(view, &CurveView::selectionChanged, this, &PropertiesPanel::refreshKey);
        connect(view, &CurveView::channelsRebuilt, this, &PropertiesPanel::refreshKey);
        connect(view, &QObject::destroyed, this, &PropertiesPanel::refreshKey);
    }
    refreshKey();
}

void PropertiesPanel::refresh()
{
    refreshNode();
    refreshClip();
    refreshKey();
}

void PropertiesPanel::refreshNode()
{
    const Node* node = findNode(model_.document(), model_.activeNode());
    nodeGroup_->setEnabled(node != nullptr);
    const Node shown = node ? *node : Node{};
    if (!nodeName_->isModified() || !nodeName_->hasFocus()) nodeName_->setText(qs(shown.name));
    const glm::dvec3 degrees = eulerFromQuat(shown.rotation, EulerOrder::XYZ) * kDegrees;
    for (int a = 0; a < 3; ++a) {
        translation_[a]->setValue(shown.translation[a]);
        rotation_[a]->setValue(degrees[a]);
        scale_[a]->setValue(shown.scale[a]);
    }
}

void PropertiesPanel::refreshClip()
{
    const Clip* clip = model_.clip();
    clipGroup_->setEnabled(clip != nullptr);
    const Clip shown = clip ? *clip : Clip{};
    if (!clipName_->isModified() || !clipName_->hasFocus()) clipName_->setText(qs(shown.name));
    duration_->setValue(shown.duration);
    fps_->setValue(shown.fps);
}

void PropertiesPanel::refreshKey()
{
    key_.reset();
    const Document& doc = model_.document();
    if (keySource_) {
        const auto& items = keySource_->selection().items();
        const auto& channels = keySource_->channels();
        // The view may not have caught up with this document yet: its channel must still
        // name the same clip and track (by id) before anything is read through it.
        if (!items.empty() && items.front().channel < channels.size() &&
            stillThere(doc, channels[items.front().channel])) {
            const Channel& channel = channels[items.front().channel];
            const ChannelKeys keys(doc, channel);
            if (items.front().key < keys.size())
                key_ = ShownKey{channel.ref, items.front().key, items.front().channel, channel.unit, channel.quat};
        }
    }
    keyGroup_->setEnabled(key_ && !key_->quat);
    refreshTrack();
    if (!key_) {
        keyChannel_->setText(tr("No key selected"));
        for (NumberField* f : {keyTime_, keyValue_, keyIn_, keyOut_}) f->setValue(0);
        return;
    }
    const Channel& channel = keySource_->channels()[key_->channel];
    const ChannelKeys keys(doc, channel);
    const QString more = keySource_->selection().size() > 1 ? tr(" (first of %1)").arg(keySource_->selection().size()) : QString();
    keyChannel_->setText(channel.label() + more);
    keyTime_->setValue(keys.time(key_->index));
    keyValue_->setValue(keys.value(key_->index) * key_->unit);
    const Key* k = keys.key(key_->index);
    keyIn_->setValue(k ? k->inSlope * key_->unit : 0);
    keyOut_->setValue(k ? k->outSlope * key_->unit : 0);
    if (k) {
        interpolation_->setCurrentIndex(static_cast<int>(k->interpolation));
        tangentMode_->setCurrentIndex(static_cast<int>(k->tangentMode));
    }
}

void PropertiesPanel::editNodeRest(int part, int axis, double value)
{
    const Node* node = findNode(model_.document(), model_.activeNode());
    if (!node) return;
    const NodeId id = node->id;
    glm::dvec3 t = node->translation, s = node->scale;
    Quat r = node->rotation;
    QString label;
    if (part == kTranslation) {
        t[axis] = value;
        label = tr("Set node translation");
    } else if (part == kScale) {
        s[axis] = value;
        label = tr("Set node scale");
    } else {
        // The other two angles are what the fields show, which read back exactly.
        glm::dvec3 degrees{rotation_[0]->value(), rotation_[1]->value(), rotation_[2]->value()};
        degrees[axis] = value;
        r = quatFromEuler(degrees / kDegrees, EulerOrder::XYZ);
        label = tr("Set node rotation");
    }
    apply(label, [&](Document d) { return setNodeRest(std::move(d), id, t, r, s); });
}

void PropertiesPanel::editKey(int field, double value)
{
    if (!key_ || key_->quat) return;
    const ShownKey k = *key_;
    const auto& before = curveAt(model_.document(), k.ref).keys;  // not used past the push
    if (k.index >= before.size()) return;
    const Key old = before[k.index];
    const double stored = value / k.unit;  // display units to stored (degrees -> radians)
    switch (field) {
    case kTime: {
        Key moved = old;
        moved.time = value;
        if (!apply(tr("Set key time"), [&](Document d) { return setKey(std::move(d), k.ref, k.index, moved); })) return;
        // The key may have passed a neighbour: select it where it went.
        if (keySource_) {
            const auto& keys = curveAt(model_.document(), k.ref).keys;
            const auto at = std::lower_bound(keys.begin(), keys.end(), value, [](const Key& a, double t) { return a.time < t; });
            Selection selection;
            selection.add({k.channel, static_cast<std::size_t>(at - keys.begin()), KeyPart::Key});
            keySource_->setSelection(selection);
        }
        return;
    }
    case kValue:
        apply(tr("Set key value"), [&](Document d) { return setKeyValue(std::move(d), k.ref, k.index, stored); });
        return;
    case kIn:
    case kOut: {
        const double in = field == kIn ? stored : old.inSlope;
        const double out = field == kOut ? stored : old.outSlope;
        apply(tr("Set key slopes"), [&](Document d) { return setKeySlopes(std::move(d), k.ref, k.index, in, out); });
        return;
    }
    }
}

template <class Edit>
bool PropertiesPanel::apply(const QString& label, Edit edit)
{
    try {
        Document doc = edit(model_.document());
        status_->clear();
        model_.push(std::move(doc), label.toStdString());
        emit edited(label);
        return true;
    } catch (const EditError& e) {
        status_->setText(tr("Not changed: %1").arg(qs(e.what())));
        refresh();  // the fields show the document again
        return false;
    }
}

}  // namespace kinema::editor
