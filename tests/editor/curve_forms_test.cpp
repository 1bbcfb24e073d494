// editor/curve_forms.h and the curve painter's polylines: drawn from the curves' runtime
// forms (model/playback_curve.h), the points equal, within 1e-9 px, the points drawn from
// ChannelKeys::evaluate (model/evaluate.h's per-sample binary search, the drawing before
// the runtime), on real third-party files (../shared/assets) in several views, and on
// Euler tracks of every order; the cache rebuilds exactly the curves an edit changed.
#include <QImage>
#include <QPainter>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "editor/channels.h"
#include "editor/curve_forms.h"
#include "editor/curve_geometry.h"
#include "editor/curve_painter.h"
#include "io/gltf_import.h"
#include "model/edits.h"
#include "tests/editor/curve_test_document.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

constexpr int kWidth = 1200, kHeight = 700;

// Views of a clip's keys: framed (as Home frames), zoomed out so the keys crowd into a few
// columns, zoomed into the middle key interval, and a window past both ends.
std::vector<ViewTransform> views(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown)
{
    QRectF b;
    if (!keyBounds(doc, channels, shown, nullptr, b)) return {};
    const double t0 = b.left(), t1 = b.right() > b.left() ? b.right() : b.left() + 1;
    const double v0 = b.top(), v1 = b.bottom() > b.top() ? b.bottom() : b.top() + 1;
    const QRectF area(80, 54, kWidth - 104, kHeight - 78);
    std::vector<ViewTransform> out(4);
    out[0].frame(t0, t1, v0, v1, area);
    out[1].frame(t0 - 40 * (t1 - t0), t1 + 40 * (t1 - t0), v0, v1, area);
    const double mid = 0.5 * (t0 + t1), span = (t1 - t0) / 50;
    out[2].frame(mid - span, mid + span, v0, v1, area);
    out[3].frame(t0 - 0.5 * (t1 - t0), t1 + 0.5 * (t1 - t0), v0 - (v1 - v0), v1 + (v1 - v0), area);
    return out;
}

// Every shown channel of every clip, in every view: the form's points against evaluate's.
// Returns the number of points compared.
std::size_t comparePoints(const Document& doc, const std::string& what)
{
    std::size_t compared = 0;
    for (std::size_t clip = 0; clip < doc.clips.size(); ++clip) {
        const std::vector<Channel> channels = buildChannels(doc, clip);
        const std::vector<char> shown = shownChannels(channels);
        CurveForms forms;
        forms.update(doc, channels, shown);
        const Selection none;
        for (const ViewTransform& view : views(doc, channels, shown)) {
            CurveScene scene;
            scene.doc = &doc;
            scene.channels = &channels;
            scene.shown = &shown;
            scene.selection = &none;
            scene.view = view;
            for (std::size_t c = 0; c < channels.size(); ++c) {
                const PlaybackCurve* form = forms.form(c);
                if (!form) {
                    qWarning() << what.c_str() << "clip" << clip << "channel" << c << "has no form";
                    return 0;
                }
                std::vector<QPointF> fromForm, fromEvaluate;
                curvePoints(scene, channels[c], form, kWidth, fromForm);
                curvePoints(scene, channels[c], nullptr, kWidth, fromEvaluate);
                if (fromForm.size() != fromEvaluate.size()) {
                    qWarning() << what.c_str() << "clip" << clip << "channel" << c << "point counts differ";
                    return 0;
                }
                for (std::size_t i = 0; i < fromForm.size(); ++i) {
                    const QPointF d = fromForm[i] - fromEvaluate[i];
                    if (std::abs(d.x()) > 1e-9 || std::abs(d.y()) > 1e-9) {
                        qWarning() << what.c_str() << "clip" << clip << "channel" << channels[c].label() << "point" << i
                                   << fromForm[i] << "!=" << fromEvaluate[i];
                        return 0;
                    }
                }
                compared += fromForm.size();
            }
        }
    }
    return compared;
}

Document eulerDocument()
{
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> angle(-3, 3), slope(-4, 4);
    Document doc;
    Scene scene;
    Node node;
    node.id = 1;
    node.name = "joint";
    node.rotation = normalize(Quat{0.2, -0.3, 0.1, 0.9});  // the rest of an empty curve
    scene.nodes.push_back(node);
    doc.scene = scene;
    Clip clip;
    clip.name = "orders";
    clip.duration = 3;
    for (EulerOrder order : {EulerOrder::XYZ, EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::ZYX}) {
        Track t = makeTrack(1, TrackKind::EulerRotation);
        t.order = order;
        for (std::size_t c = 0; c < 3; ++c) {
            Curve curve;
            for (int k = 0; k < 9; ++k) {
                Key key;
                key.time = 0.37 * k;
                key.value = angle(rng);
                key.inSlope = slope(rng);
                key.outSlope = slope(rng);
                key.interpolation = static_cast<Interpolation>(k % 3);
                curve.keys.push_back(key);
            }
            t.curves[c] = curve;
        }
        clip.tracks.push_back(t);
    }
    return addClip(doc, clip);
}

}  // namespace

class CurveFormsTest : public QObject {
    Q_OBJECT
private slots:
    void pointsEqualEvaluateOnRealFiles_data()
    {
        QTest::addColumn<QString>("file");
        // LINEAR quaternions 180 degrees apart; opposite-sign LINEAR quaternions; 127-key
        // weights; CUBICSPLINE translation, rotation and scale; STEP with LINEAR and with
        // CUBICSPLINE; the three modes in their smallest form; a 57-channel skin.
        for (const char* f : {"khronos-samples/BoxAnimated.glb", "khronos-samples/AnimatedTriangle.gltf",
                              "khronos-samples/AnimatedMorphCube.glb", "khronos-samples/rigged_figure.glb",
                              "blender-io-roundtrip/01_cs_rotate/01_cs_rotate.gltf",
                              "blender-io-roundtrip/01_cs_translate/01_cs_translate.gltf",
                              "blender-io-roundtrip/01_cs_scale/01_cs_scale.gltf",
                              "blender-io-scenes/31_interpolation_sampled__nosampling.glb",
                              "blender-io-scenes/12_anim_range_not_sampled__nosampling.glb",
                              "assimp/animation_interpolation_step.gltf", "assimp/animation_interpolation_cubic.gltf"})
            QTest::newRow(f) << QString::fromLatin1(f);
    }
    void pointsEqualEvaluateOnRealFiles()
    {
        QFETCH(QString, file);
        const std::string path = std::string(KINEMA_SHARED_DIR) + "/assets/" + file.toStdString();
        const Document doc = importGltf(path).doc;
        QVERIFY(!doc.clips.empty());
        // Four views of every channel, one point per column and more at keys.
        QVERIFY(comparePoints(doc, path) >= doc.clips.size() * 4 * (kWidth + 1));
    }

    void pointsEqualEvaluateForEveryEulerOrder()
    {
        const Document doc = eulerDocument();
        QCOMPARE(buildChannels(doc, 0).size(), std::size_t{18});
        QVERIFY(comparePoints(doc, "Euler orders") >= 18 * 4 * (kWidth + 1));
        // An empty curve draws its rest angle (in this track's order).
        Document empty = doc;
        Track& t = empty.clips[0].edit().tracks[1].edit();
        t.curves[1] = Curve{};
        QVERIFY(comparePoints(empty, "an empty Euler curve") > 0);
    }

    // A hand value through the whole chain: the quaternion track of the test document goes
    // from the identity to 90 degrees about Y in 1 s (LINEAR: slerp), so its Y component at
    // 0.5 s is sin(22.5 degrees).
    void quaternionComponentByHand()
    {
        const Document doc = test::makeDocument();
        const auto channels = buildChannels(doc, 0);
        CurveForms forms;
        forms.update(doc, channels, shownChannels(channels));
        const std::size_t y = 3 + 1;  // Euler x y z, then quaternion x y z w
        QVERIFY(channels[y].quat && channels[y].ref.curve == 1);
        PlaybackCurveCursor cursor;
        QVERIFY(std::abs(forms.form(y)->sample(0.5, cursor) - std::sin(std::numbers::pi / 8)) < 1e-10);
    }

    void rebuildsOnlyWhatAnEditChanged()
    {
        const Document doc = test::makeDocument();
        auto channels = buildChannels(doc, 0);
        auto shown = shownChannels(channels);
        CurveForms forms;
        forms.update(doc, channels, shown);
        QCOMPARE(forms.builds(), std::size_t{7});  // 3 Euler curves, 4 quaternion components
        forms.update(doc, channels, shown);        // the same document: nothing to build
        QCOMPARE(forms.builds(), std::size_t{7});
        // Moving a key of the Euler x curve changes that curve only.
        const Document moved = moveKeys(doc, channels[0].ref, {1}, 0, 0.25).doc;
        forms.update(moved, channels, shown);
        QCOMPARE(forms.builds(), std::size_t{8});
        PlaybackCurveCursor cursor;
        QCOMPARE(forms.form(0)->sample(1, cursor), 0.75);  // the moved key's new value
        // A hidden channel has no form; shown again, it is built again.
        channels[2].visible = false;
        shown = shownChannels(channels);
        forms.update(moved, channels, shown);
        QVERIFY(!forms.form(2));
        QCOMPARE(forms.builds(), std::size_t{8});
        channels[2].visible = true;
        shown = shownChannels(channels);
        forms.update(moved, channels, shown);
        QVERIFY(forms.form(2));
        QCOMPARE(forms.builds(), std::size_t{9});
        // A graph's sampled output is drawn from its samples, not a form.
        auto sampled = std::make_shared<SampledCurve>();
        sampled->times = {0, 1};
        sampled->values = {0, 1};
        channels[0].sampled = sampled;
        forms.update(moved, channels, shown);
        QVERIFY(!forms.form(0));
    }

    // The painter with the view's cache and without it draws the same image (the cache
    // changes when forms are built, never what is drawn).
    void cachedAndFreshFormsPaintTheSameImage()
    {
        const Document doc = importGltf(std::string(KINEMA_SHARED_DIR) + "/assets/blender-io-roundtrip/01_cs_rotate/01_cs_rotate.gltf").doc;
        const auto channels = buildChannels(doc, 0);
        const auto shown = shownChannels(channels);
        const Selection none;
        CurveScene scene;
        scene.doc = &doc;
        scene.channels = &channels;
        scene.shown = &shown;
        scene.selection = &none;
        scene.view = views(doc, channels, shown).front();
        QImage fresh(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied), cached = fresh;
        {
            QPainter p(&fresh);
            paintCurves(p, fresh.rect(), scene);
        }
        CurveForms forms;
        scene.forms = &forms;
        for (int i = 0; i < 2; ++i) {  // built, then kept
            QPainter p(&cached);
            paintCurves(p, cached.rect(), scene);
        }
        QCOMPARE(forms.builds(), channels.size());
        QVERIFY(fresh == cached);
    }
};

QTEST_MAIN(CurveFormsTest)
#include "curve_forms_test.moc"
