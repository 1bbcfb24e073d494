#include <QApplication>
#include <QCommandLineParser>

#include "editor/main_window.h"

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Kinema"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Kinema animation editor"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A .kinema document to open"));
    parser.process(app);

    kinema::editor::MainWindow window;
    if (!parser.positionalArguments().isEmpty()) window.openFile(parser.positionalArguments().first());
    window.show();
    return app.exec();
}
