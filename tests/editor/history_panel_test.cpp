// The History panel: one row per entry by label, a click goes to that entry, the saved mark
// follows markSaved. Rows are clicked with real mouse events (QTest, offscreen); the
// documents compared are the ones this test pushed.
#include <QListWidget>
#include <QtTest>

#include "editor/document_model.h"
#include "editor/history_panel.h"
#include "model/edits.h"
#include "model/ids.h"
#include "curve_test_document.h"

using namespace kinema;
using namespace kinema::editor;

namespace {
// The document with clip 0 renamed: a distinct value per edit.
Document renamed(const Document& doc, const std::string& name)
{
    Document next = doc;
    next.clips[0].edit().name = name;
    return next;
}
}  // namespace

class HistoryPanelTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    HistoryPanel* panel = nullptr;
    std::vector<Document> pushed;

    QListWidget* list() const { return panel->list(); }
    QStringList rows() const
    {
        QStringList texts;
        for (int i = 0; i < list()->count(); ++i) texts << list()->item(i)->text();
        return texts;
    }
    void click(int row)
    {
        QListWidgetItem* item = list()->item(row);
        QVERIFY(item);
        QTest::mouseClick(list()->viewport(), Qt::LeftButton, {}, list()->visualItemRect(item).center());
    }
    int boldRow() const
    {
        int bold = -1;
        for (int i = 0; i < list()->count(); ++i)
            if (list()->item(i)->font().bold()) bold = bold == -1 ? i : -2;  // -2: more than one
        return bold;
    }

private slots:
    void init()
    {
        Document doc = test::makeDocument();
        assignMissingIds(doc);  // as the model does, so the documents compare equal
        model = new DocumentModel;
        model->reset(doc, QStringLiteral("/tmp/c.kinema"));
        pushed.clear();
        for (const char* name : {"a", "b", "c"}) {
            doc = renamed(doc, name);
            pushed.push_back(doc);
            model->push(doc, std::string("Rename to ") + name);
        }
        panel = new HistoryPanel(*model);
        panel->resize(300, 400);
        panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel));
    }

    void cleanup()
    {
        delete panel;
        delete model;
    }

    void listsEveryEntryByLabel()
    {
        QCOMPARE(rows(), (QStringList{QStringLiteral("Original (saved)"), QStringLiteral("Rename to a"),
                                      QStringLiteral("Rename to b"), QStringLiteral("Rename to c")}));
        QCOMPARE(list()->currentRow(), 3);
        QCOMPARE(boldRow(), 3);
    }

    void clickingARowGoesToThatEntry()
    {
        click(1);
        QCOMPARE(model->history().index(), std::size_t(1));
        QVERIFY(model->document() == pushed[0]);
        QCOMPARE(model->document().clips[0]->name, std::string("a"));
        QCOMPARE(list()->currentRow(), 1);
        QCOMPARE(boldRow(), 1);
        QCOMPARE(list()->count(), 4);  // the redo entries are still listed
        click(3);
        QCOMPARE(model->history().index(), std::size_t(3));
        QVERIFY(model->document() == pushed[2]);
        click(0);
        QCOMPARE(model->history().index(), std::size_t(0));
        QCOMPARE(model->document().clips[0]->name, std::string("c"));  // the original name
    }

    void aNewEditDropsTheRedoRows()
    {
        click(1);
        model->push(renamed(model->document(), "d"), "Rename to d");
        QCOMPARE(rows(), (QStringList{QStringLiteral("Original (saved)"), QStringLiteral("Rename to a"),
                                      QStringLiteral("Rename to d")}));
        QCOMPARE(boldRow(), 2);
    }

    void theSavedMarkFollowsMarkSaved()
    {
        model->markSaved(QStringLiteral("/tmp/c.kinema"));
        QCOMPARE(rows(), (QStringList{QStringLiteral("Original"), QStringLiteral("Rename to a"),
                                      QStringLiteral("Rename to b"), QStringLiteral("Rename to c (saved)")}));
        QVERIFY(list()->item(0)->icon().isNull());
        QVERIFY(!list()->item(3)->icon().isNull());
        click(1);
        model->markSaved(QStringLiteral("/tmp/d.kinema"));
        QCOMPARE(list()->item(1)->text(), QStringLiteral("Rename to a (saved)"));
        QCOMPARE(list()->item(3)->text(), QStringLiteral("Rename to c"));
    }

    void anUnsavedDocumentHasNoMark()
    {
        model->reset(test::makeDocument(), QStringLiteral("/tmp/imported.glb"), false);
        QCOMPARE(rows(), QStringList{QStringLiteral("Original")});
        QCOMPARE(boldRow(), 0);
    }
};

QTEST_MAIN(HistoryPanelTest)
#include "history_panel_test.moc"
