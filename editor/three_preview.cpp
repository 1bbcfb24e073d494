#include "editor/three_preview.h"

#include <QAction>
#include <QDesktopServices>
#include <QFileInfo>

#include <thread>

#include "editor/document_model.h"
#include "io/gltf_export.h"
#include "io/http_server.h"
#include "io/preview_site.h"

namespace kinema::editor {

// The site (an export of one document value) and the server thread that answers from it.
struct ThreePreview::Running {
    PreviewSite site;
    HttpServer server;
    std::thread thread;
    Running(const Document& doc, const PreviewOptions& options)
        : site(doc, options), server(0, [this](const std::string& path) { return site.respond(path); })
    {
        thread = std::thread([this] { server.run(); });
    }
    ~Running()
    {
        server.stop();
        thread.join();
    }
};

ThreePreview::ThreePreview(DocumentModel& model, QObject* parent)
    : QObject(parent), model_(model), open_([](const QUrl& url) { QDesktopServices::openUrl(url); })
{
    action_ = new QAction(tr("Preview in &three.js"), this);
    action_->setObjectName(QStringLiteral("previewThreeJsAction"));
    action_->setToolTip(tr("Play the document in three.js in the browser (the current graph, else the clips)"));
    connect(action_, &QAction::triggered, this, [this] { start(); });
}

ThreePreview::~ThreePreview() = default;

void ThreePreview::stop() { running_.reset(); }

QString ThreePreview::address() const { return running_ ? QString::fromStdString(running_->server.address()) : QString(); }

bool ThreePreview::start()
{
    stop();
    const Document& doc = model_.document();
    PreviewOptions options;
    if (const BlendGraph* graph = model_.graph())
        options.graph = graph->name;
    else if (const Clip* clip = model_.clip())
        options.clip = clip->name;
    options.title = model_.path().isEmpty() ? tr("untitled").toStdString() : QFileInfo(model_.path()).fileName().toStdString();
    try {
        running_ = std::make_unique<Running>(doc, options);
    } catch (const std::exception& e) {  // PreviewError, GltfExportError, HttpError, IoError
        emit reported(tr("Preview in three.js: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    const QString url = address();
    open_(QUrl(url));
    const QString what = options.graph.empty() ? tr("the clips") : tr("graph \"%1\"").arg(QString::fromStdString(options.graph));
    emit reported(tr("Previewing %1 in three.js at %2").arg(what, url));
    return true;
}

}  // namespace kinema::editor
