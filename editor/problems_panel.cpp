#include "editor/problems_panel.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "editor/background_job.h"
#include "editor/document_model.h"
#include "editor/repair_actions.h"

namespace kinema::editor {

namespace {
constexpr int kFindingRole = Qt::UserRole + 1;
constexpr int kGraphRowRole = Qt::UserRole + 2;

std::vector<ProblemsPanel::GraphRow> graphRows(const Document& doc)
{
    std::vector<ProblemsPanel::GraphRow> rows;
    for (const auto& g : doc.graphs)
        for (GraphProblem& p : locateGraphProblems(*g, doc)) rows.push_back({g->id, std::move(p)});
    return rows;
}

bool sameRows(const std::vector<ProblemsPanel::GraphRow>& a, const std::vector<ProblemsPanel::GraphRow>& b)
{
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
        return x.graph == y.graph && x.problem.problem == y.problem.problem && x.problem.node == y.problem.node &&
               x.problem.port == y.problem.port;
    });
}

bool sameFindings(const std::vector<Finding>& a, const std::vector<Finding>& b)
{
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Finding& x, const Finding& y) {
        return x.track == y.track && x.kind == y.kind && x.severity == y.severity && x.keys == y.keys && x.times == y.times &&
               x.message == y.message && x.fix == y.fix;
    });
}

QIcon severityIcon(Severity s)
{
    QStyle* style = QApplication::style();
    switch (s) {
    case Severity::Error: return style->standardIcon(QStyle::SP_MessageBoxCritical);
    case Severity::Warning: return style->standardIcon(QStyle::SP_MessageBoxWarning);
    case Severity::Info: break;
    }
    return style->standardIcon(QStyle::SP_MessageBoxInformation);
}

QString timesText(const Finding& f)
{
    QStringList parts;
    for (std::size_t i = 0; i < f.times.size() && i < 6; ++i) parts << QString::number(f.times[i], 'g', 6);
    if (f.times.size() > 6) parts << QStringLiteral("… (%1)").arg(f.times.size());
    return parts.join(QStringLiteral(", "));
}
}  // namespace

ProblemsPanel::ProblemsPanel(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    list_ = new QTreeWidget(this);
    list_->setObjectName(QStringLiteral("problemsList"));
    list_->setColumnCount(kColumns);
    list_->setHeaderLabels({tr("Severity"), tr("Clip"), tr("Node"), tr("Track"), tr("Kind"), tr("Key times (s)"), tr("Message"), tr("Fix")});
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(true);
    list_->setContextMenuPolicy(Qt::CustomContextMenu);
    for (int c = 0; c < kColumns; ++c) list_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(kMessage, QHeaderView::Stretch);
    list_->header()->setStretchLastSection(false);

    fix_ = new QPushButton(tr("Fix"), this);
    fix_->setObjectName(QStringLiteral("fixFinding"));
    fixAll_ = new QPushButton(tr("Fix all"), this);
    fixAll_->setObjectName(QStringLiteral("fixAll"));
    fixAll_->setToolTip(tr("Apply every repair the findings suggest, as kinema-cli fix does (one undo step)"));
    report_ = new QLabel(this);
    report_->setObjectName(QStringLiteral("fixReport"));
    report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // One line (the first change; the tooltip has them all), so a report never resizes the dock.
    report_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(fix_);
    buttons->addWidget(fixAll_);
    buttons->addWidget(report_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(list_, 1);
    layout->addLayout(buttons);

    connect(list_, &QTreeWidget::currentItemChanged, this, &ProblemsPanel::currentChanged);
    connect(list_, &QTreeWidget::customContextMenuRequested, this, &ProblemsPanel::contextMenu);
    connect(fix_, &QPushButton::clicked, this, [this] {
        if (auto f = currentFinding()) fix(*f);
    });
    connect(fixAll_, &QPushButton::clicked, this, &ProblemsPanel::fixAll);
    connect(&model_, &DocumentModel::documentChanged, this, &ProblemsPanel::documentChanged);
    connect(&model_, &DocumentModel::documentReset, this, &ProblemsPanel::documentChanged);
    documentChanged();
    currentChanged();
}

void ProblemsPanel::documentChanged()
{
    const Document& doc = model_.document();
    if (diagnosed_ && *diagnosed_ == doc) return;  // shared parts compare by pointer: cheap
    diagnosed_ = doc;
    std::vector<Finding> fresh = diagnose(doc);
    ++diagnoseRuns_;
    // An edit elsewhere that leaves the findings as they were keeps the list (and its selection).
    std::vector<GraphRow> rows = graphRows(doc);
    const bool same = sameFindings(fresh, findings_) && sameRows(rows, graphProblems_);
    findings_ = std::move(fresh);
    graphProblems_ = std::move(rows);
    if (same && list_->topLevelItemCount() == static_cast<int>(findings_.size() + graphProblems_.size())) return;
    rebuild();
}

void ProblemsPanel::rebuild()
{
    list_->clear();
    const Document& doc = model_.document();
    for (std::size_t i = 0; i < findings_.size(); ++i) {
        const Finding& f = findings_[i];
        const Clip& clip = *doc.clips[f.track.clip];
        const Track& track = *clip.tracks[f.track.track];
        const int node = doc.scene->indexOf(track.node);
        const QString nodeName = node >= 0 ? QString::fromStdString(doc.scene->nodes[static_cast<std::size_t>(node)].name) : tr("(missing)");
        const std::string_view sev = toString(f.severity);
        const std::string_view kind = toString(track.kind);
        auto* item = new QTreeWidgetItem(list_);
        item->setIcon(kSeverity, severityIcon(f.severity));
        item->setText(kSeverity, QString::fromUtf8(sev.data(), static_cast<qsizetype>(sev.size())));
        item->setText(kClip, QString::fromStdString(clip.name));
        item->setText(kNode, QStringLiteral("%1 (%2)").arg(nodeName).arg(node));
        item->setText(kTrack, QStringLiteral("%1 · %2").arg(f.track.track).arg(track.kind == TrackKind::Property
                                                                                      ? QString::fromStdString(track.property)
                                                                                      : QString::fromUtf8(kind.data(), static_cast<qsizetype>(kind.size()))));
        item->setText(kKind, QString::fromStdString(f.kind));
        item->setText(kTimes, timesText(f));
        item->setText(kMessage, QString::fromStdString(f.message));
        item->setToolTip(kMessage, QString::fromStdString(f.message));
        item->setText(kFix, f.fix.empty() ? tr("none") : QString::fromStdString(f.fix));
        item->setToolTip(kFix, f.fix.empty() ? whyNoFix(f) : tr("Fix applies %1 to this track").arg(QString::fromStdString(f.fix)));
        item->setData(kSeverity, kFindingRole, static_cast<qulonglong>(i));
    }
    for (std::size_t i = 0; i < graphProblems_.size(); ++i) {
        const GraphRow& r = graphProblems_[i];
        const int g = doc.graphIndexOf(r.graph);
        const BlendGraph* graph = g >= 0 ? &doc.graphs[static_cast<std::size_t>(g)].get() : nullptr;
        const GraphNode* node = graph ? graph->find(r.problem.node) : nullptr;
        auto* item = new QTreeWidgetItem(list_);
        item->setIcon(kSeverity, severityIcon(Severity::Error));
        item->setText(kSeverity, QStringLiteral("error"));
        item->setText(kClip, graph ? tr("graph %1").arg(QString::fromStdString(graph->name)) : QString());
        item->setText(kNode, node ? QString::fromStdString(describe(*node)) : QString());
        if (node && r.problem.port >= 0) {
            const auto ports = inputPorts(node->params);
            if (static_cast<std::size_t>(r.problem.port) < ports.size())
                {
                const std::string_view port = ports[static_cast<std::size_t>(r.problem.port)];
                item->setText(kTrack, tr("input %1").arg(QString::fromUtf8(port.data(), static_cast<qsizetype>(port.size()))));
            }
        }
        item->setText(kKind, QStringLiteral("graph"));
        item->setText(kMessage, QString::fromStdString(r.problem.problem.what));
        item->setToolTip(kMessage, QString::fromStdString(r.problem.problem.where + ": " + r.problem.problem.what));
        item->setText(kFix, tr("none"));
        item->setToolTip(kFix, tr("Edit the graph in the Graph Editor"));
        item->setData(kSeverity, kFindingRole, static_cast<qulonglong>(-1));
        item->setData(kSeverity, kGraphRowRole, static_cast<qulonglong>(i));
    }
    fixAll_->setEnabled(std::any_of(findings_.begin(), findings_.end(), [](const Finding& f) { return !f.fix.empty(); }));
    // The columns resize to their contents: repaint the whole list, or rows that went away
    // can stay on screen where the columns did not change (seen after a Fix under Xvfb).
    list_->viewport()->update();
    currentChanged();
}

std::optional<std::size_t> ProblemsPanel::currentFinding() const
{
    const QTreeWidgetItem* item = list_->currentItem();
    if (!item) return std::nullopt;
    const std::size_t i = item->data(kSeverity, kFindingRole).toULongLong();
    if (i >= findings_.size()) return std::nullopt;
    return i;
}

void ProblemsPanel::selectFinding(std::size_t index)
{
    if (index < static_cast<std::size_t>(list_->topLevelItemCount())) list_->setCurrentItem(list_->topLevelItem(static_cast<int>(index)));
}

void ProblemsPanel::currentChanged()
{
    const std::optional<std::size_t> i = currentFinding();
    if (!i) {
        fix_->setEnabled(false);
        fix_->setToolTip(tr("Select a finding to fix it"));
        if (const QTreeWidgetItem* item = list_->currentItem(); item && item->data(kSeverity, kGraphRowRole).isValid()) {
            const std::size_t row = item->data(kSeverity, kGraphRowRole).toULongLong();
            if (row < graphProblems_.size()) {
                const GraphRow r = graphProblems_[row];  // a copy: the signals below may rebuild the list
                model_.setCurrentGraph(r.graph);
                if (r.problem.node != 0) model_.setCurrentGraphNode(r.problem.node);
            }
        }
        return;
    }
    const Finding& f = findings_[*i];
    fix_->setEnabled(!f.fix.empty());
    fix_->setToolTip(f.fix.empty() ? whyNoFix(f) : tr("Apply %1 to this track only (one undo step)").arg(QString::fromStdString(f.fix)));
    emit findingSelected(f);
}

bool ProblemsPanel::fix(std::size_t index)
{
    if (index >= findings_.size() || findings_[index].fix.empty()) return false;
    const Finding& f = findings_[index];
    return run(fixOptions(f), "Fix " + f.kind);  // the options are copies: the list may be rebuilt
}

bool ProblemsPanel::fixAll() { return run(RepairPlanOptions{}, "Fix all"); }

bool ProblemsPanel::run(const RepairPlanOptions& options, const std::string& label)
{
    try {
        // Fix all on a large document takes a while: off the GUI thread, cancellable, and
        // pushed only when it finished.
        const Document doc = model_.document();
        auto plan = runInBackground<RepairPlanResult>(this, tr("Repairing…"),
                                                      [doc, options](const std::atomic<bool>&) { return repairDocument(doc, options); });
        if (!plan) {
            showReport(tr("%1 cancelled: the document is unchanged").arg(QString::fromStdString(label)));
            emit reported(report_->toolTip());
            return false;
        }
        const AppliedRepair r = pushRepair(model_, RepairResult{std::move(plan->doc), std::move(plan->changes)}, label);
        showReport(r.report);
        if (r.changed) emit edited(r.report);
        else emit reported(r.report);
        return r.changed;
    } catch (const EditError& e) {
        showReport(QString::fromStdString(e.what()));
        emit reported(report_->toolTip());
        return false;
    }
}

void ProblemsPanel::showReport(const QString& report)
{
    const QStringList lines = report.split(QLatin1Char('\n'));
    report_->setText(lines.size() > 1 ? tr("%1 (+%2 more)").arg(lines.front()).arg(lines.size() - 1) : report);
    report_->setToolTip(report);
}

void ProblemsPanel::contextMenu(const QPoint& pos)
{
    QTreeWidgetItem* item = list_->itemAt(pos);
    if (!item) return;
    list_->setCurrentItem(item);
    const std::optional<std::size_t> i = currentFinding();
    if (!i) return;
    const Finding& f = findings_[*i];
    QMenu menu(this);
    QAction* fixAction = menu.addAction(f.fix.empty() ? tr("Fix (none)") : tr("Fix: %1").arg(QString::fromStdString(f.fix)));
    fixAction->setEnabled(!f.fix.empty());
    fixAction->setToolTip(whyNoFix(f));
    menu.setToolTipsVisible(true);
    QAction* allAction = menu.addAction(tr("Fix all"));
    allAction->setEnabled(fixAll_->isEnabled());
    if (trackMenu_) {
        menu.addSeparator();
        menu.addMenu(trackMenu_);
    }
    const std::size_t index = *i;
    QAction* chosen = menu.exec(list_->viewport()->mapToGlobal(pos));
    if (chosen == fixAction) fix(index);
    else if (chosen == allAction) fixAll();
}

}  // namespace kinema::editor
