#pragma once
// The curve editor's channels: one per component curve of a clip's tracks (x, y, z of a
// translation, scale or Euler rotation; x, y, z, w of a quaternion rotation; one per morph
// weight; one for a property), with the display mapping and the list's toggles.
//
// Display units: Euler rotations show degrees (stored in radians, DESIGN.md), everything
// else its stored unit. Normalised mode adds a gain and offset per channel so the curve's
// key values span -1..1. display = stored * scale + offset, with scale = unit * gain.
#include <QColor>
#include <QString>

#include <cstddef>
#include <memory>
#include <vector>

#include "editor/sampled_curve.h"
#include "model/edits.h"

namespace kinema::editor {

struct Channel {
    CurveRef ref;        // for a quaternion component, ref.curve is the component (x=0 .. w=3)
    ClipId clip = 0;     // the ids of ref's clip and track: what the toggles follow
    TrackId track = 0;
    bool quat = false;   // a component of the track's quaternion curve (shown, not editable)
    NodeId node = kNoNode;
    QString nodeName, trackName, componentName;
    QColor colour;
    double unit = 1;     // display units per stored unit: 180/pi for Euler rotations
    double gain = 1;     // normalised mode
    double offset = 0;   // normalised mode, display units
    double rest = 0;     // what a curve with no keys shows (stored units)
    // The list's toggles; `filtered` is set by the name filter and "selected node only".
    bool visible = true, locked = false, solo = false, filtered = false;
    // A blend graph's evaluated output (editor/graph_output_preview.h): drawn from these
    // samples, with no keys and read only; `ref` then addresses nothing.
    std::shared_ptr<const SampledCurve> sampled;

    double scale() const { return unit * gain; }
    double toDisplay(double stored) const { return stored * scale() + offset; }
    double toStored(double display) const { return (display - offset) / scale(); }
    bool editable() const { return !quat && !locked && !sampled; }
    QString label() const { return nodeName + QStringLiteral(" · ") + trackName + QStringLiteral(" ") + componentName; }
};

// X red, Y green, Z blue, W grey (Blender's and Maya's axis colours); morph weights and
// properties take a palette colour.
QColor axisColour(std::size_t component);
QColor paletteColour(std::size_t i);

// The channels of clip `clip` in track order. Throws EditError for a bad clip index.
std::vector<Channel> buildChannels(const Document& doc, std::size_t clip);

// The one channel of a crossfade's weight curve (node `node` of graph `graph`): what the
// curve editor shows after "Edit weight curve". Throws EditError unless it is a crossfade.
std::vector<Channel> buildWeightChannel(const Document& doc, std::size_t graph, GraphNodeId node);

// Copies visibility, lock and solo from `old` to the channels of `fresh` of the same clip
// id, track id and component (after an undo, a clip switch or a deleted track the list
// keeps what the user set on each track, wherever the track now is).
void keepToggles(std::vector<Channel>& fresh, const std::vector<Channel>& old);

// Whether a channel is drawn: visible, not filtered out, and soloed when any channel is.
std::vector<char> shownChannels(const std::vector<Channel>& channels);

// Normalised mode: sets gain and offset so each channel's key values (display units)
// span -1..1; `on == false` resets them.
void normalise(std::vector<Channel>& channels, const Document& doc, bool on);

// Read access to one channel's keys in a document, scalar or quaternion component alike.
// Values are in stored units.
class ChannelKeys {
public:
    ChannelKeys(const Document& doc, const Channel& channel);
    std::size_t size() const { return scalar_ ? scalar_->size() : quat_->keys.size(); }
    double time(std::size_t i) const { return scalar_ ? (*scalar_)[i].time : quat_->keys[i].time; }
    double value(std::size_t i) const
    {
        if (scalar_) return (*scalar_)[i].value;
        const Quat& q = quat_->keys[i].value;
        return component_ == 0 ? q.x : component_ == 1 ? q.y : component_ == 2 ? q.z : q.w;
    }
    const Key* key(std::size_t i) const { return scalar_ ? &(*scalar_)[i] : nullptr; }
    // The model's evaluation (Curve::evaluate, or the quaternion curve's component).
    double evaluate(double t) const;
    // First key at or after t (binary search).
    std::size_t lowerBound(double t) const;
    // What evaluate() reads, for building its runtime form (editor/curve_forms.h): the
    // scalar curve and its fallback, or the quaternion curve, the component and the rest
    // rotation; both null for a graph's samples.
    const Curve* curve() const { return curve_; }
    double rest() const { return rest_; }
    const QuatCurve* quatCurve() const { return quat_; }
    int quatComponent() const { return component_; }
    const Quat& restQuat() const { return restQuat_; }

private:
    const std::vector<Key>* scalar_ = nullptr;
    const Curve* curve_ = nullptr;
    const QuatCurve* quat_ = nullptr;
    const SampledCurve* sampled_ = nullptr;
    int component_ = 0;
    double rest_ = 0;
    Quat restQuat_;
};

}  // namespace kinema::editor
