// The dope sheet's marks where keys are dense (editor/dope_painter.h): a mocap track has a
// key a frame, a tenth of a pixel apart when the whole clip is framed. Drawn one diamond
// each, their dark outlines covered each other's fill and the row looked empty (seen on
// bench/make_large_gltf.py's 18,000-key file). Painted here into an image and read back.
#include <QImage>
#include <QPainter>
#include <QtTest>

#include "editor/dope_painter.h"
#include "editor/dope_rows.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

const QColor kTrackMark(205, 205, 205), kSelected(255, 160, 40);
constexpr int kWidth = 1000, kHeight = 120;

// One track row with keys every `step` s from 0 to 10 s, the view framing 0..10 s over
// x = 250..950.
struct Sheet {
    std::vector<DopeRow> rows;
    MarkSet selection;
    DopeScene scene;
    Sheet(double step)
    {
        DopeRow row;
        row.track = 7;
        for (int k = 0; k * step <= 10 + 1e-9; ++k) {
            row.times.push_back(k * step);
            row.marks.push_back({7, k * step});
        }
        rows.push_back(row);
        scene.rows = &rows;
        scene.selection = &selection;
        scene.duration = 10;
        scene.view.frame(0, 10, 0, 1, QRectF(250, 0, 700, 1));
    }
    QImage paint() const
    {
        QImage image(kWidth, kHeight, QImage::Format_RGB32);
        QPainter p(&image);
        paintDopeSheet(p, image.rect(), scene);
        return image;
    }
    QPoint at(double t) const { return {int(std::lround(scene.view.x(t))), int(dopeRowTop(0, 0) + kDopeRowHeight / 2.0)}; }
};

}  // namespace

class DopePainterTest : public QObject {
    Q_OBJECT

private slots:
    void denseKeysShowAsABarOfTheirColour()
    {
        // 60 fps over 10 s: 601 keys, 0.12 px apart.
        const Sheet sheet(1.0 / 60);
        const QImage image = sheet.paint();
        for (double t : {1.0, 3.3, 5.0, 8.7})
            QCOMPARE(image.pixelColor(sheet.at(t)), kTrackMark);
    }

    void aSelectedStretchOfADenseRowShowsSelected()
    {
        Sheet sheet(1.0 / 60);
        for (int k = 180; k <= 300; ++k) sheet.selection.insert({7, k / 60.0});  // 3 s .. 5 s
        const QImage image = sheet.paint();
        QCOMPARE(image.pixelColor(sheet.at(4.0)), kSelected);
        QCOMPARE(image.pixelColor(sheet.at(7.0)), kTrackMark);
        QCOMPARE(image.pixelColor(sheet.at(1.5)), kTrackMark);
    }

    void sparseKeysStayDiamondsWithTheBandBetween()
    {
        // A key a second: 70 px apart, each a diamond; halfway between them, the row's band.
        const Sheet sheet(1.0);
        const QImage image = sheet.paint();
        QCOMPARE(image.pixelColor(sheet.at(4.0)), kTrackMark);
        QVERIFY(image.pixelColor(sheet.at(4.5)) != kTrackMark);
    }
};

QTEST_MAIN(DopePainterTest)
#include "dope_painter_test.moc"
