#pragma once
// View > Preview in three.js (docs/PREVIEW.md): the current document served on 127.0.0.1
// by the same server and page as `kinema-cli preview` (io/preview_site.h), in this process
// on a thread of its own, and opened in the default browser. It plays the current graph
// when one is picked (with the three.js mixer recipe), else every clip with the current
// one first. Each start serves the document as it is then (a new address); the server
// stops when the next one starts and when the editor quits.
#include <QObject>
#include <QString>
#include <QUrl>

#include <functional>
#include <memory>

class QAction;

namespace kinema::editor {

class DocumentModel;

class ThreePreview : public QObject {
    Q_OBJECT
public:
    ThreePreview(DocumentModel& model, QObject* parent);
    ~ThreePreview() override;

    QAction* action() const { return action_; }
    // Serves the document now; false (and `reported` says why) when it cannot.
    bool start();
    void stop();
    // "http://127.0.0.1:PORT/" while serving, else empty.
    QString address() const;
    // What opens the page (default QDesktopServices::openUrl); tests replace it.
    void setBrowserOpener(std::function<void(const QUrl&)> open) { open_ = std::move(open); }

signals:
    void reported(const QString& message);

private:
    struct Running;
    DocumentModel& model_;
    QAction* action_ = nullptr;
    std::function<void(const QUrl&)> open_;
    std::unique_ptr<Running> running_;
};

}  // namespace kinema::editor
