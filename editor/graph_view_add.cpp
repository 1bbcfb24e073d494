// GraphView's ways to add nodes: the search palette (Tab, right click, a wire dragged into
// empty space) and clips dropped from the Outliner.
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QVBoxLayout>

#include "editor/document_model.h"
#include "editor/graph_view.h"
#include "editor/outliner.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
const QStringList kKinds = {QStringLiteral("Crossfade"), QStringLiteral("Additive"), QStringLiteral("Mask"),
                            QStringLiteral("Time scale"), QStringLiteral("Output")};

bool isSubsequence(const QString& needle, const QString& hay)
{
    qsizetype at = 0;
    for (const QChar c : needle) {
        at = hay.indexOf(c, at, Qt::CaseInsensitive);
        if (at < 0) return false;
        ++at;
    }
    return true;
}
}  // namespace

QStringList GraphView::paletteEntries(const QString& filter) const
{
    QStringList all = kKinds;
    // From an input port the new node must have an output (not Output); from an output
    // port it must have an input (not Clip).
    if (paletteFor_ && !paletteFor_->output) all.removeAll(QStringLiteral("Output"));
    if (!paletteFor_ || !paletteFor_->output)
        for (const auto& clip : model_.document().clips) all << QStringLiteral("Clip: ") + QString::fromStdString(clip->name);
    QStringList out;
    for (const QString& e : all)
        if (isSubsequence(filter, e)) out << e;
    return out;
}

void GraphView::openPalette(QPointF scenePos)
{
    if (!model_.graph()) return;
    closePalette();
    paletteAt_ = scenePos;
    palette_ = new QFrame(this, Qt::Popup);
    palette_->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(palette_);
    paletteFilter_ = new QLineEdit(palette_);
    paletteFilter_->setPlaceholderText(tr("Add node..."));
    paletteList_ = new QListWidget(palette_);
    layout->addWidget(paletteFilter_);
    layout->addWidget(paletteList_);
    const auto refill = [this](const QString& text) {
        paletteList_->clear();
        paletteList_->addItems(paletteEntries(text));
        paletteList_->setCurrentRow(0);
    };
    refill({});
    connect(paletteFilter_, &QLineEdit::textChanged, palette_, refill);
    connect(paletteFilter_, &QLineEdit::returnPressed, palette_, [this] {
        if (QListWidgetItem* item = paletteList_->currentItem()) addFromPalette(item->text());
        closePalette();
    });
    connect(paletteList_, &QListWidget::itemActivated, palette_, [this](QListWidgetItem* item) {
        addFromPalette(item->text());
        closePalette();
    });
    connect(palette_, &QObject::destroyed, this, [this, mine = palette_] {
        if (palette_ != mine) return;  // an older palette, closed when this one opened
        paletteFor_.reset();
        palette_ = nullptr;
        paletteFilter_ = nullptr;
        paletteList_ = nullptr;
    });
    palette_->move(mapToGlobal(mapFromScene(scenePos)));
    palette_->resize(220, 240);
    palette_->show();
    paletteFilter_->setFocus();
}

void GraphView::closePalette()
{
    if (palette_) palette_->close();
}

void GraphView::addFromPalette(const QString& entry)
{
    const int index = model_.currentGraphIndex();
    if (index < 0) return;
    GraphNode node;
    node.x = paletteAt_.x();
    node.y = paletteAt_.y();
    const QString clipPrefix = QStringLiteral("Clip: ");
    if (entry.startsWith(clipPrefix)) node.params.emplace<ClipNode>().clip = entry.mid(clipPrefix.size()).toStdString();
    else if (entry == kKinds[0]) node.params.emplace<CrossfadeNode>();
    else if (entry == kKinds[1]) node.params.emplace<AdditiveNode>();
    else if (entry == kKinds[2]) node.params.emplace<MaskNode>();
    else if (entry == kKinds[3]) node.params.emplace<TimeScaleNode>();
    else node.params.emplace<OutputNode>();
    try {
        const auto graph = static_cast<std::size_t>(index);
        Document doc = addGraphNode(model_.document(), graph, std::move(node));
        if (paletteFor_) {  // opened by a wire dragged into empty space: connect it, same step
            const GraphNodeId added = graphAt(doc, graph).nodes.back().id;
            const Edge edge = paletteFor_->output ? Edge{paletteFor_->node, paletteFor_->port, added, 0}
                                                  : Edge{added, 0, paletteFor_->node, paletteFor_->port};
            doc = kinema::connect(std::move(doc), graph, edge);
        }
        model_.push(std::move(doc), "Add graph node");
    } catch (const EditError& e) {
        lastRefusal_ = QString::fromStdString(e.what());
    }
}

void GraphView::dragEnterEvent(QDragEnterEvent* event)
{
    if (model_.graph() && event->mimeData()->hasFormat(QString::fromLatin1(kClipIdMime))) event->acceptProposedAction();
    else event->ignore();
}

void GraphView::dragMoveEvent(QDragMoveEvent* event)
{
    if (model_.graph() && event->mimeData()->hasFormat(QString::fromLatin1(kClipIdMime))) event->acceptProposedAction();
    else event->ignore();
}

void GraphView::dropEvent(QDropEvent* event)
{
    const int index = model_.currentGraphIndex();
    const QByteArray id = event->mimeData()->data(QString::fromLatin1(kClipIdMime));
    const int clip = model_.document().clipIndexOf(static_cast<ClipId>(id.toUInt()));
    if (index < 0 || clip < 0) return event->ignore();
    GraphNode node;
    const QPointF at = mapToScene(event->position().toPoint());
    node.x = at.x();
    node.y = at.y();
    node.params.emplace<ClipNode>().clip = model_.document().clips[static_cast<std::size_t>(clip)]->name;
    model_.push(addGraphNode(model_.document(), static_cast<std::size_t>(index), std::move(node)), "Add graph node");
    event->acceptProposedAction();
}

}  // namespace kinema::editor
