#include "editor/reduce_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

#include <QPushButton>

#include <algorithm>
#include <cmath>

#include "editor/background_job.h"
#include "editor/document_model.h"

namespace kinema::editor {

std::vector<TrackId> reduceTargets(const DocumentModel& model)
{
    std::vector<TrackId> out;
    const Clip* clip = model.clip();
    if (!clip) return out;
    const auto& nodes = model.selectedNodes();
    for (const auto& track : clip->tracks)
        if (nodes.empty() || std::find(nodes.begin(), nodes.end(), track->node) != nodes.end()) out.push_back(track->id);
    return out;
}

std::optional<ReduceReport> reduceKeys(DocumentModel& model, const ReduceOptions& options, const std::vector<TrackId>& tracks,
                                       QWidget* parent)
{
    const Clip* clip = model.clip();
    if (!clip || tracks.empty()) return std::nullopt;
    const Document doc = model.document();
    const ClipId id = clip->id;
    struct Outcome {
        Document doc;
        ReduceReport report;
    };
    auto outcome = runInBackground<Outcome>(parent, QObject::tr("Reducing keys…"), [doc, id, tracks, options](const std::atomic<bool>&) {
        Outcome o;
        o.doc = reduceClipTracks(doc, id, tracks, options, o.report);
        return o;
    });
    if (!outcome) return std::nullopt;
    if (std::none_of(outcome->report.tracks.begin(), outcome->report.tracks.end(), [](const TrackReduction& r) { return r.changed; }))
        return outcome->report;
    model.push(std::move(outcome->doc), "Reduce keys");
    return outcome->report;
}

namespace {
QDoubleSpinBox* toleranceBox(double value, int decimals, double step, const QString& suffix, const char* name)
{
    auto* box = new QDoubleSpinBox;
    box->setObjectName(QString::fromLatin1(name));
    box->setDecimals(decimals);
    box->setRange(std::pow(10.0, -decimals), 1e3);
    box->setSingleStep(step);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}
}  // namespace

ReduceDialog::ReduceDialog(const DocumentModel& model, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Reduce Keys"));
    const ReduceOptions defaults;
    mode_ = new QComboBox;
    mode_->setObjectName(QStringLiteral("reduceMode"));
    mode_->addItem(tr("Cubic (Hermite keys)"));
    mode_->addItem(tr("Linear"));
    position_ = toleranceBox(defaults.positionTolerance, 8, 1e-4, {}, "positionTolerance");
    rotation_ = toleranceBox(defaults.rotationToleranceDeg, 6, 0.01, tr(" °"), "rotationTolerance");
    scale_ = toleranceBox(defaults.scaleTolerance, 8, 1e-4, {}, "scaleTolerance");
    weight_ = toleranceBox(defaults.scalarTolerance, 8, 1e-4, {}, "weightTolerance");
    auto* form = new QFormLayout(this);
    const std::size_t tracks = reduceTargets(model).size();
    const Clip* clip = model.clip();
    form->addRow(new QLabel(clip ? tr("%n track(s) of clip \"%1\" (%2)", nullptr, static_cast<int>(tracks))
                                       .arg(QString::fromStdString(clip->name),
                                            model.selectedNodes().empty() ? tr("every track") : tr("the selected nodes'"))
                                 : tr("No clip is open.")));
    form->addRow(tr("Mode"), mode_);
    form->addRow(tr("Position tolerance"), position_);
    form->addRow(tr("Rotation tolerance"), rotation_);
    form->addRow(tr("Scale tolerance"), scale_);
    form->addRow(tr("Weight tolerance"), weight_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Reduce"));
    buttons->button(QDialogButtonBox::Ok)->setEnabled(tracks > 0);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

ReduceOptions ReduceDialog::options() const
{
    ReduceOptions o;
    o.mode = mode_->currentIndex() == 1 ? ReduceOptions::Mode::Linear : ReduceOptions::Mode::Cubic;
    o.positionTolerance = position_->value();
    o.rotationToleranceDeg = rotation_->value();
    o.scaleTolerance = scale_->value();
    o.scalarTolerance = weight_->value();
    return o;
}

QString reduceSummary(const ReduceReport& report)
{
    std::size_t changed = 0;
    double worst = 0;  // the largest error as a share of its track's tolerance
    for (const TrackReduction& r : report.tracks) {
        if (!r.changed) continue;
        ++changed;
        if (r.tolerance > 0) worst = std::max(worst, r.largestError / r.tolerance);
    }
    if (changed == 0) return QObject::tr("Nothing to reduce: no track of the %n chosen can lose a key within the tolerance.", nullptr,
                                         static_cast<int>(report.tracks.size()));
    return QObject::tr("%1 key times became %2 on %3 of %4 tracks. The largest deviation is %5% of its track's tolerance.")
        .arg(report.keysBefore)
        .arg(report.keysAfter)
        .arg(changed)
        .arg(report.tracks.size())
        .arg(QString::number(100 * worst, 'f', 0));
}

}  // namespace kinema::editor
