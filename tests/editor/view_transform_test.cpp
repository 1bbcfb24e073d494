// editor/view_transform.h: world <-> pixels, zoom about a point, pan. Hand calculations.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "editor/view_transform.h"

using namespace kinema;
using namespace kinema::editor;

class ViewTransformTest : public QObject {
    Q_OBJECT
private slots:
    void transformRoundTripsAndZoomsAboutAPoint()
    {
        ViewTransform v{-1, 2, 150, 40};
        QCOMPARE(v.x(0), 150.0);
        QCOMPARE(v.y(0), 80.0);
        QCOMPARE(v.timeAt(v.x(1.75)), 1.75);
        const QPointF p(333, 121);
        const double t = v.timeAt(p.x()), val = v.valueAt(p.y());
        v.zoomAt(p, 2, 0.5);
        QCOMPARE(v.sx, 300.0);
        QCOMPARE(v.sy, 20.0);
        QVERIFY(std::abs(v.timeAt(p.x()) - t) < 1e-12);
        QVERIFY(std::abs(v.valueAt(p.y()) - val) < 1e-12);
        v.panBy(QPointF(30, -20));  // content follows the mouse
        QVERIFY(std::abs(v.timeAt(p.x() + 30) - t) < 1e-12);
        QVERIFY(std::abs(v.valueAt(p.y() - 20) - val) < 1e-12);
    }
};

QTEST_MAIN(ViewTransformTest)
#include "view_transform_test.moc"
