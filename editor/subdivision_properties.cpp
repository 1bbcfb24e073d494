#include "editor/subdivision_properties.h"

#include <QComboBox>
#include <QFormLayout>
#include <QSignalBlocker>

#include "editor/document_model.h"

namespace kinema::editor {

SubdivisionProperties::SubdivisionProperties(DocumentModel& model, QWidget* parent) : QGroupBox(tr("Subdivision"), parent), model_(model)
{
    setObjectName(QStringLiteral("subdivisionGroup"));
    level_ = new QComboBox(this);
    level_->addItems({tr("Off"), tr("1"), tr("2"), tr("3")});
    level_->setToolTip(tr("Subdivision preview: the mesh as a subdivision cage refined with OpenSubdiv to this level"));
    scheme_ = new QComboBox(this);
    scheme_->addItems({tr("Loop (triangles)"), tr("Catmull-Clark (quad cage)")});
    scheme_->setToolTip(tr("Catmull-Clark pairs the triangles of quads exported as triangle pairs back into quads"));
    auto* form = new QFormLayout(this);
    form->addRow(tr("Preview level"), level_);
    form->addRow(tr("Scheme"), scheme_);
    connect(level_, &QComboBox::activated, this, &SubdivisionProperties::edit);
    connect(scheme_, &QComboBox::activated, this, &SubdivisionProperties::edit);
    connect(&model_, &DocumentModel::documentReset, this, &SubdivisionProperties::refresh);
    connect(&model_, &DocumentModel::documentChanged, this, &SubdivisionProperties::refresh);
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, &SubdivisionProperties::refresh);
    refresh();
}

void SubdivisionProperties::refresh()
{
    const Document& doc = model_.document();
    if (!doc.source.sharesWith(seen_)) {
        seen_ = doc.source;
        nodeMeshes_ = meshesOfNodes(*doc.source);
        marks_ = subdivisionMarks(*doc.source);
    }
    const int node = doc.scene->indexOf(model_.activeNode());
    mesh_ = node >= 0 && static_cast<std::size_t>(node) < nodeMeshes_.size() ? nodeMeshes_[static_cast<std::size_t>(node)] : -1;
    setEnabled(mesh_ >= 0);
    const auto mark = mesh_ >= 0 && static_cast<std::size_t>(mesh_) < marks_.meshes.size() ? marks_.meshes[static_cast<std::size_t>(mesh_)] : std::nullopt;
    const QSignalBlocker a(level_), b(scheme_);
    level_->setCurrentIndex(mark ? mark->level : 0);
    scheme_->setCurrentIndex(mark && mark->scheme == SubdivScheme::Catmark ? 1 : 0);
    scheme_->setEnabled(mark.has_value());
}

void SubdivisionProperties::edit()
{
    if (mesh_ < 0) return;
    std::optional<SubdivisionMark> mark;
    if (level_->currentIndex() > 0) mark = SubdivisionMark{level_->currentIndex(), scheme_->currentIndex() == 1 ? SubdivScheme::Catmark : SubdivScheme::Loop};
    Document doc = model_.document();
    SourceAsset source = withSubdivisionMark(*doc.source, mesh_, mark);
    if (source == *doc.source) return;
    doc.source = std::move(source);
    const QString label = mark ? tr("Subdivision preview %1 (%2)").arg(mark->level).arg(QLatin1String(toString(mark->scheme)))
                               : tr("Subdivision preview off");
    model_.push(std::move(doc), label.toStdString());
    emit edited(label);
}

}  // namespace kinema::editor
