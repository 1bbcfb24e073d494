#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>

#include <cstdio>
#include <cstring>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/main_window.h"
#include "editor/problems_panel.h"

int main(int argc, char** argv)
{
    // Without a display Qt aborts before it parses anything: help needs no window, and a
    // real run gets a message saying what to do instead of Qt's plugin error.
    const bool platformChosen = !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
    const bool display = !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
    if (!platformChosen && !display) {
        bool help = false;
        for (int i = 1; i < argc; ++i)
            help |= !std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "--help-all");
        if (!help) {
            std::fprintf(stderr, "kinema: no display (DISPLAY is not set). Run it under xvfb-run, or use kinema-cli.\n");
            return 2;
        }
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Kinema"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Kinema animation editor"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A .kinema, .gltf or .glb file to open"));
    const QCommandLineOption autosaveOption(QStringLiteral("autosave-seconds"),
                                            QStringLiteral("Autosave interval in seconds (0: off); default: the setting, 60"),
                                            QStringLiteral("S"));
    parser.addOption(autosaveOption);
    const QCommandLineOption noRecoveryOption(QStringLiteral("no-recovery"),
                                              QStringLiteral("Do not offer the autosave of a previous run that did not quit cleanly"));
    parser.addOption(noRecoveryOption);
    const QCommandLineOption clipOption(QStringLiteral("clip"), QStringLiteral("Show clip NAME in the curve editor"),
                                        QStringLiteral("NAME"));
    const QCommandLineOption selectOption(QStringLiteral("select-all"),
                                          QStringLiteral("Select every key of the clip shown (for screenshots)"));
    parser.addOption(clipOption);
    const QCommandLineOption graphOption(QStringLiteral("graph"), QStringLiteral("Show graph NAME (played by the timeline)"),
                                         QStringLiteral("NAME"));
    parser.addOption(graphOption);
    parser.addOption(selectOption);
    const QCommandLineOption normalisedOption(QStringLiteral("normalised"),
                                              QStringLiteral("Start the curve editor in normalised mode"));
    parser.addOption(normalisedOption);
    const QCommandLineOption findingOption(QStringLiteral("select-finding"),
                                           QStringLiteral("Select finding N in the Problems panel (for screenshots)"),
                                           QStringLiteral("N"));
    parser.addOption(findingOption);
    const QCommandLineOption fixOption(QStringLiteral("fix-finding"),
                                       QStringLiteral("Fix finding N as its Fix button does (for screenshots)"), QStringLiteral("N"));
    parser.addOption(fixOption);
    const QCommandLineOption raiseOption(QStringLiteral("raise"),
                                         QStringLiteral("Show and raise the dock NAME, e.g. problemsDock (for screenshots)"),
                                         QStringLiteral("NAME"));
    parser.addOption(raiseOption);
    const QCommandLineOption timeOption(QStringLiteral("time"), QStringLiteral("Start at time S seconds (for screenshots)"),
                                        QStringLiteral("S"));
    parser.addOption(timeOption);
    const QCommandLineOption nodeOption(QStringLiteral("select-node"), QStringLiteral("Select the scene node NAME (for screenshots)"),
                                        QStringLiteral("NAME"));
    parser.addOption(nodeOption);
    const QCommandLineOption watchOption(QStringLiteral("watch-node"),
                                         QStringLiteral("Watch node ID of the graph shown, as its eye does (for screenshots)"), QStringLiteral("ID"));
    parser.addOption(watchOption);
    const QCommandLineOption trackOption(QStringLiteral("select-track"),
                                         QStringLiteral("Make track N of the clip shown the channel list's current row (for screenshots)"),
                                         QStringLiteral("N"));
    parser.addOption(trackOption);
    parser.process(app);

    kinema::editor::MainWindow window;
    if (parser.isSet(autosaveOption)) window.setAutosaveSeconds(parser.value(autosaveOption).toDouble());
    const bool restored = !parser.isSet(noRecoveryOption) && window.offerRecovery();
    if (!restored && !parser.positionalArguments().isEmpty()) window.openFile(parser.positionalArguments().first());
    if (parser.isSet(clipOption) && !window.selectClip(parser.value(clipOption)))
        qWarning("no clip named %s", qPrintable(parser.value(clipOption)));
    if (parser.isSet(graphOption)) {
        const kinema::Document& doc = window.model().document();
        const int g = doc.graphIndex(parser.value(graphOption).toStdString());
        if (g < 0) qWarning("no graph named %s", qPrintable(parser.value(graphOption)));
        else window.model().setCurrentGraph(doc.graphs[static_cast<std::size_t>(g)]->id);
    }
    if (parser.isSet(timeOption)) window.model().setTime(parser.value(timeOption).toDouble());
    if (parser.isSet(watchOption)) window.model().setWatchedGraphNode(parser.value(watchOption).toUInt());
    if (parser.isSet(nodeOption)) {
        const kinema::Scene& scene = *window.model().document().scene;
        bool found = false;
        for (const kinema::Node& node : scene.nodes)
            if (QString::fromStdString(node.name) == parser.value(nodeOption)) {
                window.model().setSelectedNodes({node.id});
                found = true;
                break;
            }
        if (!found) qWarning("no node named %s", qPrintable(parser.value(nodeOption)));
    }
    window.show();
    if (parser.isSet(raiseOption)) {
        if (auto* dock = window.findChild<QDockWidget*>(parser.value(raiseOption))) {
            dock->show();
            dock->raise();
        } else {
            qWarning("no dock named %s", qPrintable(parser.value(raiseOption)));
        }
    }
    if (parser.isSet(trackOption) && !window.curveEditor()->showTrack(parser.value(trackOption).toULongLong(), {}))
        qWarning("no track %s in the clip shown", qPrintable(parser.value(trackOption)));
    if (parser.isSet(normalisedOption)) window.curveEditor()->setNormalised(true);
    if (parser.isSet(selectOption)) window.curveEditor()->view()->selectAll();
    if (parser.isSet(findingOption)) window.problemsPanel()->selectFinding(parser.value(findingOption).toULongLong());
    if (parser.isSet(fixOption)) window.problemsPanel()->fix(parser.value(fixOption).toULongLong());
    return app.exec();
}
