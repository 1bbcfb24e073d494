#include "editor/graph_node_properties.h"

#include "editor/mask_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>

#include "editor/document_model.h"
#include "editor/number_field.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }
}  // namespace

GraphNodeProperties::GraphNodeProperties(DocumentModel& model, QWidget* parent)
    : QGroupBox(tr("Graph node"), parent), model_(model)
{
    setObjectName(QStringLiteral("graphNodeGroup"));
    form_ = new QFormLayout(this);
    node_ = new QComboBox(this);
    name_ = new QLineEdit(this);
    clip_ = new QComboBox(this);
    start_ = new NumberField(this);
    speed_ = new NumberField(this);
    loop_ = new QComboBox(this);
    loop_->addItems({tr("Once"), tr("Repeat"), tr("Ping-pong")});  // LoopMode's order
    mode_ = new QComboBox(this);
    mode_->addItems({tr("Constant"), tr("Curve"), tr("Timed")});  // CrossfadeMode's order
    weight_ = new NumberField(this);
    duration_ = new NumberField(this);
    warp_ = new QCheckBox(tr("Warp (both inputs clips)"), this);
    reference_ = new NumberField(this);
    scale_ = new NumberField(this);
    mask_ = new MaskEditor(model_, this);
    connect(mask_, &MaskEditor::edited, this, &GraphNodeProperties::edited);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    form_->addRow(tr("Node"), node_);
    form_->addRow(tr("Name"), name_);
    form_->addRow(tr("Clip"), clip_);
    form_->addRow(tr("Mode"), mode_);
    form_->addRow(tr("Weight"), weight_);
    form_->addRow(tr("Start (s)"), start_);
    form_->addRow(tr("Duration (s)"), duration_);
    form_->addRow(QString(), warp_);
    form_->addRow(tr("Speed"), speed_);
    form_->addRow(tr("Loop"), loop_);
    form_->addRow(tr("Reference time (s)"), reference_);
    form_->addRow(tr("Time scale"), scale_);
    form_->addRow(tr("Mask"), mask_);
    form_->addRow(status_);

    connect(node_, &QComboBox::activated, this, [this](int i) { model_.setCurrentGraphNode(node_->itemData(i).toUInt()); });
    connect(name_, &QLineEdit::editingFinished, this, [this] {
        const GraphNode* n = node();
        if (!n || !name_->isModified()) return;
        name_->setModified(false);
        const std::string name = name_->text().trimmed().toStdString();
        if (name == n->name) return;
        const GraphNodeId id = n->id;
        const auto g = static_cast<std::size_t>(model_.currentGraphIndex());
        try {
            model_.push(renameGraphNode(model_.document(), g, id, name), "Rename graph node");
            emit edited(tr("Rename graph node"));
        } catch (const EditError& e) {
            status_->setText(tr("Not changed: %1").arg(qs(e.what())));
            refresh();
        }
    });
    connect(clip_, &QComboBox::activated, this, [this](int i) {
        const std::string clip = clip_->itemText(i).toStdString();
        editParams<ClipNode>(tr("Set clip"), [&](ClipNode& c) { c.clip = clip; });
    });
    connect(start_, &NumberField::edited, this, [this](double v) {
        if (node() && std::holds_alternative<ClipNode>(node()->params))
            editParams<ClipNode>(tr("Set clip start"), [&](ClipNode& c) { c.start = v; });
        else
            editParams<CrossfadeNode>(tr("Set crossfade start"), [&](CrossfadeNode& c) { c.start = v; });
    });
    connect(speed_, &NumberField::edited, this, [this](double v) { editParams<ClipNode>(tr("Set speed"), [&](ClipNode& c) { c.speed = v; }); });
    connect(loop_, &QComboBox::activated, this,
            [this](int i) { editParams<ClipNode>(tr("Set loop"), [&](ClipNode& c) { c.loop = static_cast<LoopMode>(i); }); });
    connect(mode_, &QComboBox::activated, this, [this](int i) {
        editParams<CrossfadeNode>(tr("Set crossfade mode"), [&](CrossfadeNode& c) { c.mode = static_cast<CrossfadeMode>(i); });
    });
    connect(weight_, &NumberField::edited, this, [this](double v) {
        if (node() && std::holds_alternative<AdditiveNode>(node()->params))
            editParams<AdditiveNode>(tr("Set layer weight"), [&](AdditiveNode& a) { a.weight = v; });
        else
            editParams<CrossfadeNode>(tr("Set crossfade weight"), [&](CrossfadeNode& c) { c.weight = v; });
    });
    connect(duration_, &NumberField::edited, this,
            [this](double v) { editParams<CrossfadeNode>(tr("Set crossfade duration"), [&](CrossfadeNode& c) { c.duration = v; }); });
    connect(warp_, &QCheckBox::clicked, this,
            [this](bool on) { editParams<CrossfadeNode>(tr("Set warp"), [&](CrossfadeNode& c) { c.warp = on; }); });
    connect(reference_, &NumberField::edited, this,
            [this](double v) { editParams<AdditiveNode>(tr("Set reference time"), [&](AdditiveNode& a) { a.referenceTime = v; }); });
    connect(scale_, &NumberField::edited, this,
            [this](double v) { editParams<TimeScaleNode>(tr("Set time scale"), [&](TimeScaleNode& t) { t.scale = v; }); });

    connect(&model_, &DocumentModel::documentReset, this, &GraphNodeProperties::refresh);
    connect(&model_, &DocumentModel::documentChanged, this, &GraphNodeProperties::refresh);
    connect(&model_, &DocumentModel::currentGraphChanged, this, &GraphNodeProperties::refresh);
    connect(&model_, &DocumentModel::currentGraphNodeChanged, this, &GraphNodeProperties::refresh);
    refresh();
}

const GraphNode* GraphNodeProperties::node() const
{
    const BlendGraph* g = model_.graph();
    return g ? g->find(model_.currentGraphNode()) : nullptr;
}

template <class Params, class Change>
void GraphNodeProperties::editParams(const QString& label, Change change)
{
    const GraphNode* n = node();
    if (!n || !std::holds_alternative<Params>(n->params)) return;
    Params params = std::get<Params>(n->params);
    change(params);
    if (params == std::get<Params>(n->params)) return;  // the same value again is not an edit
    // graph/'s rules for a node's own parameters (weights in [0, 1], durations > 0, ...).
    if (const auto problems = parameterProblems(params); !problems.empty()) {
        status_->setText(tr("Not changed: %1").arg(QString::fromStdString(problems.front())));
        refresh();
        return;
    }
    try {
        model_.push(setGraphNodeParams(model_.document(), static_cast<std::size_t>(model_.currentGraphIndex()), n->id, params),
                    label.toStdString());
        status_->clear();
        emit edited(label);
    } catch (const EditError& e) {
        status_->setText(tr("Not changed: %1").arg(qs(e.what())));
        refresh();
    }
}

void GraphNodeProperties::show(QWidget* field, bool on) { form_->setRowVisible(field, on); }

void GraphNodeProperties::refresh()
{
    const BlendGraph* g = model_.graph();
    setVisible(g != nullptr);
    if (!g) return;
    node_->clear();
    for (const GraphNode& n : g->nodes) node_->addItem(qs(describe(n)), n.id);
    const GraphNode* n = node();
    node_->setCurrentIndex(n ? node_->findData(n->id) : -1);
    const auto* c = n ? std::get_if<ClipNode>(&n->params) : nullptr;
    const auto* f = n ? std::get_if<CrossfadeNode>(&n->params) : nullptr;
    const auto* a = n ? std::get_if<AdditiveNode>(&n->params) : nullptr;
    const auto* t = n ? std::get_if<TimeScaleNode>(&n->params) : nullptr;
    const auto* m = n ? std::get_if<MaskNode>(&n->params) : nullptr;
    show(name_, n != nullptr);
    show(clip_, c);
    show(speed_, c);
    show(loop_, c);
    show(start_, c || (f && f->mode == CrossfadeMode::Timed));
    show(mode_, f);
    show(weight_, a || (f && f->mode == CrossfadeMode::Constant));
    show(duration_, f && f->mode == CrossfadeMode::Timed);
    show(warp_, f && f->mode == CrossfadeMode::Timed);
    show(reference_, a);
    show(scale_, t);
    show(mask_, m);
    if (!n) return;
    if (!name_->isModified()) name_->setText(qs(n->name));
    if (c) {
        clip_->clear();
        for (const auto& clip : model_.document().clips) clip_->addItem(qs(clip->name));
        clip_->setCurrentIndex(clip_->findText(qs(c->clip)));
        start_->setValue(c->start);
        speed_->setValue(c->speed);
        loop_->setCurrentIndex(static_cast<int>(c->loop));
    }
    if (f) {
        mode_->setCurrentIndex(static_cast<int>(f->mode));
        weight_->setValue(f->weight);
        start_->setValue(f->start);
        duration_->setValue(f->duration);
        warp_->setChecked(f->warp);
    }
    if (a) {
        weight_->setValue(a->weight);
        reference_->setValue(a->referenceTime);
    }
    if (t) scale_->setValue(t->scale);
}

}  // namespace kinema::editor
