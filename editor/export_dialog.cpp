#include "editor/export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QVBoxLayout>

#include "io/export_findings.h"

namespace kinema::editor {

namespace {
struct FormatInfo {
    ExportFormat format;
    const char* name;
    const char* suffix;
};
constexpr FormatInfo kFormats[] = {{ExportFormat::Glb, "glTF binary (.glb)", "glb"},
                                   {ExportFormat::Gltf, "glTF (.gltf + .bin)", "gltf"},
                                   {ExportFormat::ThreeJson, "three.js clip JSON (.json)", "json"},
                                   {ExportFormat::ThreeRecipe, "three.js mixer recipe of a graph (.json)", "json"}};
const char* const kModes[] = {"cubic", "linear", "step"};
}  // namespace

ExportDialog::ExportDialog(const Document& doc, const QString& suggested, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Export"));
    setObjectName(QStringLiteral("exportDialog"));
    QSettings settings;
    format_ = new QComboBox(this);
    for (const FormatInfo& f : kFormats) format_->addItem(tr(f.name));
    mode_ = new QComboBox(this);
    mode_->addItems({tr("Cubic (exact CUBICSPLINE)"), tr("Linear, baked at the frame rate"), tr("Step")});
    fps_ = new QDoubleSpinBox(this);
    fps_->setRange(1, 1000);
    fps_->setDecimals(3);
    tolerance_ = new QDoubleSpinBox(this);
    tolerance_->setRange(1e-6, 10);
    tolerance_->setDecimals(6);
    tolerance_->setSuffix(QStringLiteral(" °"));
    tolerance_->setToolTip(tr("How far an Euler rotation's quaternion keys may stray from it"));

    exportClips_ = new QRadioButton(tr("Clips"), this);
    bakeGraph_ = new QRadioButton(tr("Bake graph"), this);
    bakeGraph_->setObjectName(QStringLiteral("bakeGraph"));
    clips_ = new QListWidget(this);
    for (const auto& clip : doc.clips) {
        auto* item = new QListWidgetItem(QString::fromStdString(clip->name), clips_);
        item->setCheckState(Qt::Checked);
    }
    graph_ = new QComboBox(this);
    for (const auto& g : doc.graphs) graph_->addItem(QString::fromStdString(g->name));
    bakeGraph_->setEnabled(!doc.graphs.empty());
    exportClips_->setChecked(true);

    // glTF only: the subdivision cages (or every mesh) written refined (docs/EXPORT.md).
    subdivide_ = new QComboBox(this);
    subdivide_->setObjectName(QStringLiteral("exportSubdivide"));
    subdivide_->addItem(tr("No: meshes as they are"));
    for (int level = 1; level <= 3; ++level) subdivide_->addItem(tr("Subdivision cages at level %1").arg(level));
    for (int level = 1; level <= 3; ++level) subdivide_->addItem(tr("Every mesh at level %1").arg(level));
    subdivide_->setToolTip(tr("Write meshes refined with OpenSubdiv (three.js has no subdivision surfaces)"));

    output_ = new QLineEdit(suggested, this);
    output_->setObjectName(QStringLiteral("exportOutput"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* file = new QHBoxLayout;
    file->addWidget(output_, 1);
    file->addWidget(browse);
    why_ = new QLabel(this);
    why_->setWordWrap(true);
    why_->setObjectName(QStringLiteral("exportWhy"));
    findings_ = new QLabel(this);
    findings_->setWordWrap(true);
    findings_->setObjectName(QStringLiteral("exportFindings"));
    findings_->setTextFormat(Qt::PlainText);
    for (const Finding& f : exportFindings(doc))
        findingLines_.emplace_back(QString::fromStdString(doc.clips[f.track.clip]->name), QString::fromStdString(exportFindingWarning(doc, f)));

    auto* form = new QFormLayout;
    form->addRow(tr("Format"), format_);
    form->addRow(tr("Keys"), mode_);
    form->addRow(tr("Frame rate"), fps_);
    form->addRow(tr("Euler fit tolerance"), tolerance_);
    form->addRow(tr("Subdivide"), subdivide_);
    auto* what = new QHBoxLayout;
    what->addWidget(exportClips_);
    what->addWidget(bakeGraph_);
    what->addWidget(graph_, 1);
    form->addRow(tr("Export"), what);
    form->addRow(QString(), clips_);
    form->addRow(tr("File"), file);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(why_);
    layout->addWidget(findings_);
    layout->addWidget(buttons_);

    // The last choices (Settings' default export options).
    format_->setCurrentIndex(settings.value(QStringLiteral("export/format"), 0).toInt());
    mode_->setCurrentIndex(settings.value(QStringLiteral("export/mode"), 0).toInt());
    fps_->setValue(settings.value(QStringLiteral("export/fps"), doc.clips.empty() ? 30.0 : doc.clips.front()->fps).toDouble());
    tolerance_->setValue(settings.value(QStringLiteral("export/toleranceDegrees"), 0.01).toDouble());

    connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::formatChanged);
    connect(mode_, &QComboBox::currentIndexChanged, this, &ExportDialog::refresh);
    connect(exportClips_, &QRadioButton::toggled, this, &ExportDialog::refresh);
    connect(clips_, &QListWidget::itemChanged, this, &ExportDialog::refresh);
    connect(output_, &QLineEdit::textChanged, this, &ExportDialog::refresh);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(buttons_, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    formatChanged();
    output_->setFocus();  // the file is what changes most often
    output_->selectAll();
}

void ExportDialog::formatChanged()
{
    // The file's suffix follows the format.
    const FormatInfo& f = kFormats[format_->currentIndex()];
    QString path = output_->text();
    if (!path.isEmpty()) {
        const QFileInfo info(path);
        path = info.dir().filePath(info.completeBaseName() + QLatin1Char('.') + QLatin1String(f.suffix));
        output_->setText(path);
    }
    if (f.format == ExportFormat::ThreeRecipe) bakeGraph_->setChecked(true);
    refresh();
}

void ExportDialog::refresh()
{
    const ExportFormat format = kFormats[format_->currentIndex()].format;
    const bool recipe = format == ExportFormat::ThreeRecipe;
    mode_->setEnabled(!recipe);
    exportClips_->setEnabled(!recipe);
    fps_->setEnabled(!recipe && (mode_->currentIndex() == 1 || bakeGraph_->isChecked()));
    tolerance_->setEnabled(!recipe && mode_->currentIndex() == 0);
    subdivide_->setEnabled(format == ExportFormat::Glb || format == ExportFormat::Gltf);
    clips_->setEnabled(exportClips_->isChecked());
    graph_->setEnabled(bakeGraph_->isChecked());
    QString why;
    if (format == ExportFormat::ThreeJson && mode_->currentIndex() == 0)
        why = tr("three.js clip JSON has no cubic keys: Linear at the frame rate is written.");
    if (recipe && graph_->count() == 0) why = tr("The document has no graph to write a recipe of.");
    bool anyClip = false;
    for (int i = 0; i < clips_->count(); ++i) anyClip |= clips_->item(i)->checkState() == Qt::Checked;
    const bool ok = !output_->text().trimmed().isEmpty() && (bakeGraph_->isChecked() ? graph_->count() > 0 : anyClip);
    if (!anyClip && exportClips_->isChecked()) why = tr("Choose at least one clip.");
    why_->setText(why);
    // The findings of the clips chosen (a baked graph is new motion: none to show).
    QStringList lines;
    for (const auto& [clip, line] : findingLines_) {
        bool chosen = false;
        for (int i = 0; i < clips_->count(); ++i)
            chosen |= clips_->item(i)->text() == clip && clips_->item(i)->checkState() == Qt::Checked;
        if (chosen && !bakeGraph_->isChecked()) lines << line;
    }
    constexpr int kShown = 6;
    const int more = static_cast<int>(lines.size()) - kShown;
    if (more > 0) lines = lines.mid(0, kShown) << tr("… and %1 more (kinema-cli diagnose lists them all)").arg(more);
    findings_->setText(lines.isEmpty() ? QString()
                                       : tr("Exported as the document plays them, these are errors three.js will show too:") +
                                             QStringLiteral("\n• ") + lines.join(QStringLiteral("\n• ")));
    findings_->setVisible(!lines.isEmpty());
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

void ExportDialog::browse()
{
    const FormatInfo& f = kFormats[format_->currentIndex()];
    const QString path = QFileDialog::getSaveFileName(this, tr("Export to"), output_->text(),
                                                      tr(f.name) + QStringLiteral(" (*.%1)").arg(QLatin1String(f.suffix)));
    if (!path.isEmpty()) output_->setText(path);
}

ExportRequest ExportDialog::request() const
{
    ExportRequest r;
    r.format = kFormats[format_->currentIndex()].format;
    r.mode = mode_->currentIndex() == 0 ? gltf::ExportMode::Cubic : mode_->currentIndex() == 1 ? gltf::ExportMode::Linear : gltf::ExportMode::Step;
    r.fps = fps_->value();
    r.toleranceDegrees = tolerance_->value();
    if (bakeGraph_->isChecked()) {
        r.graph = graph_->currentText().toStdString();
        r.bake.mode = BakeOptions::Mode::Linear;
        r.bake.fps = fps_->value();
    } else {
        bool all = true;
        for (int i = 0; i < clips_->count(); ++i) {
            if (clips_->item(i)->checkState() == Qt::Checked) r.clips.push_back(clips_->item(i)->text().toStdString());
            else all = false;
        }
        if (all) r.clips.clear();  // every clip, in document order
    }
    if (subdivide_->isEnabled() && subdivide_->currentIndex() > 0) {
        r.subdivideLevel = (subdivide_->currentIndex() - 1) % 3 + 1;
        r.subdivideAll = subdivide_->currentIndex() > 3;
    }
    r.output = output_->text().trimmed();
    return r;
}

void ExportDialog::accept()
{
    QSettings settings;
    settings.setValue(QStringLiteral("export/format"), format_->currentIndex());
    settings.setValue(QStringLiteral("export/mode"), mode_->currentIndex());
    settings.setValue(QStringLiteral("export/fps"), fps_->value());
    settings.setValue(QStringLiteral("export/toleranceDegrees"), tolerance_->value());
    QDialog::accept();
}

}  // namespace kinema::editor
