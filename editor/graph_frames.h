#pragma once
// Comment frames in the graph editor: the item that paints one from the model (it holds
// only the frame's id), its geometry, and which nodes a frame holds.
#include <QColor>
#include <QGraphicsItem>
#include <QRectF>

#include <cstdint>

#include "model/blend_graph.h"

namespace kinema::editor {

class DocumentModel;

namespace frame_geometry {
constexpr double kTitle = 26;   // the title bar: drag to move, double-click to rename
constexpr double kGrip = 14;    // the bottom-right square: drag to resize
constexpr double kMinWidth = 80, kMinHeight = 50;
constexpr double kMargin = 30;  // around the nodes a new frame wraps
inline QRectF rect(const CommentFrame& f) { return {f.x, f.y, f.width, f.height}; }
inline QRectF titleBar(const CommentFrame& f) { return {f.x, f.y, f.width, kTitle}; }
inline QRectF grip(const CommentFrame& f) { return {f.x + f.width - kGrip, f.y + f.height - kGrip, kGrip, kGrip}; }
}  // namespace frame_geometry

inline QColor frameColour(const CommentFrame& f) { return QColor::fromRgb(static_cast<QRgb>(f.colour)); }
// The colours the frame's context menu offers, 0xRRGGBB.
inline constexpr std::uint32_t kFrameColours[] = {0x5a7896, 0x5a9660, 0x96785a, 0x965a78, 0x8c8c46, 0x646464};

// A frame holds a node when the node's whole box (as shown) lies inside the frame.
inline bool frameHolds(const QRectF& frame, const QRectF& node) { return frame.contains(node); }

// Painted behind wires and nodes (z -1); scene coordinates are the frame's own.
class FrameItem : public QGraphicsItem {
public:
    FrameItem(const DocumentModel& model, CommentFrameId frame) : model_(model), frame_(frame) {}
    CommentFrameId frame() const { return frame_; }
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    const CommentFrame* find() const;
    const DocumentModel& model_;
    CommentFrameId frame_;
};

}  // namespace kinema::editor
