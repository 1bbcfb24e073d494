#include "editor/curve_editor.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "editor/curve_view.h"
#include "editor/document_model.h"

namespace kinema::editor {

namespace {
enum Column { kName, kVisible, kLocked, kSolo };
constexpr int kChannelRole = Qt::UserRole + 1;  // channel index on component rows
constexpr int kNodeRole = Qt::UserRole + 2;     // node id on node rows
}  // namespace

CurveEditor::CurveEditor(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    view_ = new CurveView(model_, this);

    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    filter_ = new QLineEdit(left);
    filter_->setPlaceholderText(tr("Filter channels"));
    filter_->setClearButtonEnabled(true);
    filter_->setObjectName(QStringLiteral("channelFilter"));
    selectedNodeOnly_ = new QCheckBox(tr("Selected node only"), left);
    selectedNodeOnly_->setObjectName(QStringLiteral("selectedNodeOnly"));
    list_ = new QTreeWidget(left);
    list_->setColumnCount(4);
    list_->setHeaderLabels({tr("Channel"), tr("V"), tr("L"), tr("S")});
    list_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
    for (int c : {kVisible, kLocked, kSolo}) {
        list_->header()->setSectionResizeMode(c, QHeaderView::Fixed);
        list_->header()->resizeSection(c, 26);
    }
    list_->header()->setStretchLastSection(false);
    leftLayout->addWidget(filter_);
    leftLayout->addWidget(selectedNodeOnly_);
    leftLayout->addWidget(list_);

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    auto* options = new QHBoxLayout;
    auto* snapTime = new QCheckBox(tr("Snap to frames"), right);
    auto* snapValue = new QCheckBox(tr("Snap values"), right);
    auto* step = new QDoubleSpinBox(right);
    step->setDecimals(4);
    step->setRange(0.0001, 1e6);
    step->setValue(view_->snap().valueStep);
    auto* normalised = new QCheckBox(tr("Normalised"), right);
    normalised_ = normalised;
    options->addWidget(snapTime);
    options->addWidget(snapValue);
    options->addWidget(step);
    options->addWidget(normalised);
    options->addStretch();
    rightLayout->addLayout(options);
    rightLayout->addWidget(view_, 1);
    auto* numeric = new QHBoxLayout;
    const QString names[4] = {tr("Time (s)"), tr("Value"), tr("In slope"), tr("Out slope")};
    for (int i = 0; i < 4; ++i) {
        numeric->addWidget(new QLabel(names[i], right));
        fields_[i] = new QLineEdit(right);
        fields_[i]->setObjectName(QStringLiteral("field%1").arg(i));
        fields_[i]->setEnabled(false);
        numeric->addWidget(fields_[i]);
        connect(fields_[i], &QLineEdit::editingFinished, this, [this, i] { fieldEdited(i); });
    }
    rightLayout->addLayout(numeric);

    auto* splitter = new QSplitter(this);
    splitter->addWidget(left);
    splitter->addWidget(right);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({260, 900});
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(splitter);

    connect(snapTime, &QCheckBox::toggled, this, [this](bool on) { view_->snap().time = on; });
    connect(snapValue, &QCheckBox::toggled, this, [this](bool on) { view_->snap().value = on; });
    connect(step, &QDoubleSpinBox::valueChanged, this, [this](double v) { view_->snap().valueStep = v; });
    connect(normalised, &QCheckBox::toggled, view_, &CurveView::setNormalised);
    connect(filter_, &QLineEdit::textChanged, this, &CurveEditor::applyFilter);
    connect(selectedNodeOnly_, &QCheckBox::toggled, this, &CurveEditor::applyFilter);
    // A row selects its node in every panel (the document's node selection), and a node
    // selected elsewhere becomes the list's current node; "Selected node only" reads it.
    connect(list_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (!item) return;
        while (item->parent()) item = item->parent();
        const auto node = static_cast<NodeId>(item->data(kName, kNodeRole).toUInt());
        if (node != kNoNode && model_.activeNode() != node) model_.setSelectedNodes({node});
    });
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, [this] {
        const NodeId active = model_.activeNode();
        QTreeWidgetItem* current = list_->currentItem();
        while (current && current->parent()) current = current->parent();
        if (active != kNoNode && (!current || current->data(kName, kNodeRole).toUInt() != active))
            for (int n = 0; n < list_->topLevelItemCount(); ++n)
                if (list_->topLevelItem(n)->data(kName, kNodeRole).toUInt() == active) list_->setCurrentItem(list_->topLevelItem(n));
        if (selectedNodeOnly_->isChecked()) applyFilter();
    });
    connect(list_, &QTreeWidget::itemChanged, this, &CurveEditor::listItemChanged);
    connect(list_, &QTreeWidget::currentItemChanged, this, &CurveEditor::currentTrackChanged);
    connect(view_, &CurveView::selectionChanged, this, &CurveEditor::showSelectedKey);
    connect(view_, &CurveView::edited, this, &CurveEditor::edited);
    connect(view_, &CurveView::channelsRebuilt, this, &CurveEditor::rebuildList);
    rebuildList();
}

void CurveEditor::setNormalised(bool on) { normalised_->setChecked(on); }

bool CurveEditor::showTrack(std::size_t track, const std::vector<double>& times)
{
    const auto& channels = view_->channels();
    QTreeWidgetItem* row = nullptr;
    std::vector<KeyId> ids, whole;
    for (int n = 0; n < list_->topLevelItemCount(); ++n) {
        QTreeWidgetItem* nodeItem = list_->topLevelItem(n);
        for (int t = 0; t < nodeItem->childCount(); ++t) {
            QTreeWidgetItem* trackItem = nodeItem->child(t);
            for (int c = 0; c < trackItem->childCount(); ++c) {
                const std::size_t i = trackItem->child(c)->data(kName, kChannelRole).toULongLong();
                if (i >= channels.size() || channels[i].ref.track != track) continue;
                row = trackItem;
                const ChannelKeys keys(model_.document(), channels[i]);
                for (std::size_t k = 0; k < keys.size(); ++k) whole.push_back({i, k, KeyPart::Key});
                for (double time : times) {
                    const std::size_t k = keys.lowerBound(time - 1e-9);
                    if (k < keys.size() && std::abs(keys.time(k) - time) <= 1e-9) ids.push_back({i, k, KeyPart::Key});
                }
            }
        }
    }
    if (!row) return false;
    list_->setCurrentItem(row);
    // Frame the whole track, so the keys are seen in their context at the track's scale
    // (a quaternion's components beside Euler degrees would be a flat line otherwise).
    Selection selection;
    selection.set(std::move(whole));
    view_->setSelection(selection);
    view_->frameSelection();
    view_->setViewTransform(view_->viewTransform());  // keep this framing when the window resizes
    selection.set(std::move(ids));
    view_->setSelection(std::move(selection));
    return true;
}

int CurveEditor::currentTrack() const
{
    QTreeWidgetItem* item = list_->currentItem();
    if (!item || !item->parent()) return -1;  // none, or a node row
    if (item->childCount() > 0) item = item->child(0);  // a track row: its first component
    const QVariant index = item->data(kName, kChannelRole);
    const auto& channels = view_->channels();
    if (!index.isValid() || index.toULongLong() >= channels.size()) return -1;
    if (channels[index.toULongLong()].ref.isWeightCurve()) return -1;  // a crossfade's curve, no track
    if (channels[index.toULongLong()].sampled) return -1;              // a graph's output, no track
    return static_cast<int>(channels[index.toULongLong()].ref.track);
}

void CurveEditor::rebuildList()
{
    list_->clear();
    const auto& channels = view_->channels();
    QTreeWidgetItem* node = nullptr;
    QTreeWidgetItem* track = nullptr;
    auto toggles = [](QTreeWidgetItem* item, bool v, bool l, bool s) {
        item->setCheckState(kVisible, v ? Qt::Checked : Qt::Unchecked);
        item->setCheckState(kLocked, l ? Qt::Checked : Qt::Unchecked);
        item->setCheckState(kSolo, s ? Qt::Checked : Qt::Unchecked);
    };
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const Channel& ch = channels[i];
        if (!node || node->text(kName) != ch.nodeName) {
            node = new QTreeWidgetItem(list_, {ch.nodeName});
            node->setData(kName, kNodeRole, ch.node);
            node->setExpanded(true);
            track = nullptr;
        }
        if (!track || i == 0 || channels[i - 1].ref.track != ch.ref.track) {
            track = new QTreeWidgetItem(node, {ch.trackName});
            track->setExpanded(true);
            toggles(track, true, false, false);
        }
        auto* item = new QTreeWidgetItem(track, {ch.componentName.isEmpty() ? ch.trackName : ch.componentName});
        item->setData(kName, kChannelRole, static_cast<qulonglong>(i));
        item->setForeground(kName, ch.colour);
        item->setToolTip(kName, ch.label());
        toggles(item, ch.visible, ch.locked, ch.solo);
    }
    applyFilter();
}

// Also called for every check state the list sets itself while it is filled: a row whose
// state already matches its channel changes nothing, so no guard flag is needed.
void CurveEditor::listItemChanged(QTreeWidgetItem* item, int column)
{
    if (column == kName) return;
    const Qt::CheckState state = item->checkState(column);
    if (item->childCount() > 0) {
        // A track row sets its components (each comes back here).
        for (int i = 0; i < item->childCount(); ++i) item->child(i)->setCheckState(column, state);
        return;
    }
    const QVariant index = item->data(kName, kChannelRole);
    if (!index.isValid()) return;
    Channel& ch = view_->channels()[index.toULongLong()];
    bool& toggle = column == kVisible ? ch.visible : column == kLocked ? ch.locked : ch.solo;
    if (toggle == (state == Qt::Checked)) return;
    toggle = state == Qt::Checked;
    view_->channelsChanged();
}

void CurveEditor::applyFilter()
{
    auto& channels = view_->channels();
    const QString text = filter_->text().trimmed();
    // "Selected node only": the document's selected nodes (all channels when none is).
    const std::vector<NodeId>& selected = model_.selectedNodes();
    const bool onlySelected = selectedNodeOnly_->isChecked() && !selected.empty();
    for (int n = 0; n < list_->topLevelItemCount(); ++n) {
        QTreeWidgetItem* nodeItem = list_->topLevelItem(n);
        for (int t = 0; t < nodeItem->childCount(); ++t) {
            QTreeWidgetItem* trackItem = nodeItem->child(t);
            for (int c = 0; c < trackItem->childCount(); ++c) {
                QTreeWidgetItem* row = trackItem->child(c);
                Channel& ch = channels[row->data(kName, kChannelRole).toULongLong()];
                const bool nameOk = text.isEmpty() || ch.label().contains(text, Qt::CaseInsensitive);
                const bool nodeOk = !onlySelected || std::find(selected.begin(), selected.end(), ch.node) != selected.end();
                ch.filtered = !(nameOk && nodeOk);
            }
        }
    }
    view_->channelsChanged();
}

void CurveEditor::showSelectedKey()
{
    const auto& sel = view_->selection();
    const auto& channels = view_->channels();
    const Key* key = nullptr;
    const Channel* ch = nullptr;
    for (const KeyId& id : sel.items()) {
        if (id.channel >= channels.size() || channels[id.channel].quat) continue;
        ch = &channels[id.channel];
        const Curve& curve = curveAt(model_.document(), ch->ref);
        if (id.key < curve.keys.size()) key = &curve.keys[id.key];
        break;
    }
    const double values[4] = {key ? key->time : 0, key ? ch->toDisplay(key->value) : 0,
                              key ? key->inSlope * ch->scale() : 0, key ? key->outSlope * ch->scale() : 0};
    for (int i = 0; i < 4; ++i) {
        fields_[i]->setEnabled(key != nullptr);
        fields_[i]->setText(key ? QString::number(values[i], 'g', 10) : QString());
    }
}

void CurveEditor::fieldEdited(int field)
{
    // editingFinished also comes on focus loss: only text the user typed is applied (setText
    // clears isModified), so the 10 digits shown never round a key that was not edited.
    if (view_->selection().empty() || !fields_[field]->isModified()) return;
    fields_[field]->setModified(false);
    bool ok = false;
    const double v = fields_[field]->text().toDouble(&ok);
    if (!ok) return showSelectedKey();
    KeyFields f;
    static const char* const labels[] = {"Set key time", "Set key value", "Set in slope", "Set out slope"};
    (field == 0 ? f.time : field == 1 ? f.value : field == 2 ? f.inSlope : f.outSlope) = v;
    view_->setFields(f, tr(labels[field]));
    showSelectedKey();
}

}  // namespace kinema::editor
