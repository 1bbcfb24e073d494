#pragma once
// The curves the curve editor draws, in the playback runtime's form for one curve
// (model/playback_curve.h), kept between paints. The view repaints on every mouse move of
// a drag; only the curves the move changed are built again, the others keep their form.
//
// A channel keeps its form while its curve is the same object with the same fallback (a
// document's curves are shared immutable values: an edit makes a new curve, Cow<T>), and
// its buffers when it is rebuilt. The cache holds a copy of the document it last saw (its
// shared parts only), so a curve it remembers stays alive and no new curve can take its
// address. An explicit object the view owns and passes in (CurveScene::forms), not a
// hidden cache.
#include <cstddef>
#include <vector>

#include "editor/channels.h"
#include "model/playback_curve.h"

namespace kinema::editor {

class CurveForms {
public:
    // Brings the forms of the shown channels up to date with doc; the others are dropped
    // (their buffers kept).
    void update(const Document& doc, const std::vector<Channel>& channels, const std::vector<char>& shown);
    // The form of channel c after update(); null for a graph's samples or a hidden channel.
    const PlaybackCurve* form(std::size_t c) const;
    // How many forms were built so far (tests: what an edit rebuilds).
    std::size_t builds() const { return builds_; }

private:
    void refresh(const std::vector<Channel>& channels, const std::vector<char>& shown);

    struct Entry {
        const void* source = nullptr;  // the Curve or QuatCurve the form was built from
        int component = 0;
        double rest = 0;
        Quat restQuat;
        PlaybackCurve form;
    };
    Document doc_;
    std::vector<Entry> entries_;
    std::size_t builds_ = 0;
};

}  // namespace kinema::editor
