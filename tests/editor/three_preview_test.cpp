// View > Preview in three.js serves the current document with the preview page, in
// process, and stops when the window goes (docs/PREVIEW.md). No browser: the opener is
// replaced, and the page is fetched over a real socket. The page's playback is tested in
// chromium (tests/conformance/preview_browser.mjs).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QMenuBar>
#include <QRegularExpression>
#include <QStatusBar>
#include <QtTest>

#include "editor/document_model.h"
#include "editor/main_window.h"
#include "editor/three_preview.h"

using kinema::editor::MainWindow;
using kinema::editor::ThreePreview;

namespace {
// A socket connected to 127.0.0.1:port, or -1.
int connectTo(int port)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) return fd;
    ::close(fd);
    return -1;
}

// GET `path` from the server at `url` with a plain HTTP/1.1 request; the whole answer.
QByteArray get(const QUrl& url, const QByteArray& path)
{
    const int fd = connectTo(url.port());
    if (fd < 0) return {};
    const QByteArray request = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    ::send(fd, request.constData(), static_cast<std::size_t>(request.size()), MSG_NOSIGNAL);
    QByteArray answer;
    char buffer[65536];
    for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) answer.append(buffer, n);
    ::close(fd);
    return answer;
}

QAction* previewAction(MainWindow& window)
{
    return window.findChild<QAction*>(QStringLiteral("previewThreeJsAction"));
}
}  // namespace

class ThreePreviewTest : public QObject {
    Q_OBJECT
private slots:
    void theActionServesThePageAndTheDocumentAndOpensTheBrowser()
    {
        auto window = std::make_unique<MainWindow>();
        QVERIFY(window->openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        const auto& doc = window->model().document();
        window->model().setCurrentClip(doc.clips[1]->id);  // look_around
        QList<QUrl> opened;
        window->threePreview()->setBrowserOpener([&](const QUrl& url) { opened.push_back(url); });
        QAction* action = previewAction(*window);
        QVERIFY(action);
        QVERIFY(!action->associatedObjects().isEmpty());  // in the View menu
        action->trigger();
        const QString address = window->threePreview()->address();
        QVERIFY2(QRegularExpression(QStringLiteral("^http://127\\.0\\.0\\.1:\\d+/$")).match(address).hasMatch(), qPrintable(address));
        QCOMPARE(opened, QList<QUrl>{QUrl(address)});
        QVERIFY2(window->statusBar()->currentMessage().contains(address), qPrintable(window->statusBar()->currentMessage()));
        const QByteArray page = get(QUrl(address), "/");
        QVERIFY2(page.startsWith("HTTP/1.1 200 OK\r\n"), page.left(200).constData());
        QVERIFY(page.contains("<title>Kinema preview in three.js</title>"));
        QVERIFY(page.contains("/three/build/three.module.js"));  // three.js from this server
        const QByteArray manifest = get(QUrl(address), "/preview.json");
        QVERIFY2(manifest.contains("\"start\":\"look_around\""), manifest.constData());
        QVERIFY(get(QUrl(address), "/scene.glb").contains("\r\n\r\nglTF"));  // the GLB magic
        // The server goes with the window.
        const QUrl url(address);
        window.reset();
        QCOMPARE(connectTo(url.port()), -1);  // refused: nothing listens there any more
    }

    void theCurrentGraphIsPlayedWithItsRecipeAndOneThreeJsCannotPlayIsRefused()
    {
        MainWindow window;
        QVERIFY(window.openFile(QStringLiteral(KINEMA_SOURCE_DIR "/resources/demo.kinema")));
        window.threePreview()->setBrowserOpener([](const QUrl&) {});
        const auto& doc = window.model().document();
        const int recipe = doc.graphIndex("nod_look_recipe");
        const int masked = doc.graphIndex("lamp_performance");
        QVERIFY(recipe >= 0 && masked >= 0);
        window.model().setCurrentGraph(doc.graphs[static_cast<std::size_t>(recipe)]->id);
        QVERIFY(window.threePreview()->start());
        const QString first = window.threePreview()->address();
        const QByteArray manifest = get(QUrl(first), "/preview.json");
        QVERIFY2(manifest.contains("\"name\":\"nod_look_recipe\"") && manifest.contains("\"format\":\"kinema-three-recipe\""),
                 manifest.constData());
        // lamp_performance has a mask node: the preview says so and serves nothing.
        window.model().setCurrentGraph(doc.graphs[static_cast<std::size_t>(masked)]->id);
        QVERIFY(!window.threePreview()->start());
        QVERIFY(window.threePreview()->address().isEmpty());
        const QString message = window.statusBar()->currentMessage();
        QVERIFY2(message.contains(QStringLiteral("needs baking")) && message.contains(QStringLiteral("\"arm only\"")), qPrintable(message));
    }
};

QTEST_MAIN(ThreePreviewTest)
#include "three_preview_test.moc"
