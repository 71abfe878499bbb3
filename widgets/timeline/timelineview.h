#pragma once
// timeline/: the timeline under the canvas: ruler, keyframe markers, scrubbing, playback bar.

#include "anim/footlock.h"
#include "project/project.h"

#include <QColor>
#include <QWidget>

#include <set>
#include <vector>

namespace linea {

class Document;

/**
 * The frame ruler and keyframe track, custom-painted like Pencil2D's TimeLineCells. Its state
 * comes from the Document; the key selection is view state and lives here. Click or drag in the
 * ruler (or click in the track) to scrub; drag keys to retime them (one undo step per drag);
 * Ctrl + click toggles a key, Shift + click selects a range, a drag in the empty track selects
 * with a rubber band; Ctrl + wheel zooms the ruler, the wheel scrolls it; right click: key menu.
 * Zoomed out all the way the whole sequence fits the width (the default, kept while the view is
 * resized or the sequence changes length); scrolling stops at the sequence's ends, so the strip
 * always ends with the sequence.
 */
class TimelineView : public QWidget
{
    Q_OBJECT

public:
    static constexpr int kRulerHeight = 24;
    static constexpr int kTrackHeight = 34;
    static constexpr int kMargin = 8;

    explicit TimelineView(Document *document, QWidget *parent = nullptr);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    double pixelsPerFrame() const { return mPixelsPerFrame; }
    /** Zooms to ppf (between the whole sequence and kMaxPixelsPerFrame), keeping the frame under anchorX. */
    void setPixelsPerFrame(double ppf, double anchorX = -1);
    /** The zoom that shows the whole sequence in the view's width. */
    double fitPixelsPerFrame() const;
    /** True while the zoom follows the view's width (the user has not zoomed in). */
    bool fitsSequence() const { return mFit; }
    /** Pixels scrolled right, between 0 and maxScroll(). */
    double scroll() const { return mScroll; }
    double maxScroll() const;
    void setScroll(double pixels);
    /** The x of the end of the sequence (the right edge of its last frame). */
    double sequenceEndX() const;

    static constexpr double kMaxPixelsPerFrame = 60;
    /** Horizontal position of a frame's centre, and the frame under x (may be outside the sequence). */
    double frameX(int frame) const;
    int frameAt(double x) const;
    /** The track's centre line, where the key markers sit. */
    int trackY() const { return kRulerHeight + kTrackHeight / 2; }
    /** The fill of a key marker: breakdowns kBreakdownColour, keys with strokes white, others grey. */
    static QColor keyColour(const Keyframe &key);
    static inline const QColor kBreakdownColour = QColor(100, 215, 225);

    /** Selected keyframes (frames), sorted. */
    std::vector<int> selectedFrames() const { return {mSelection.begin(), mSelection.end()}; }
    void setSelectedFrames(const std::vector<int> &frames);
    /** The selection, or the current frame's keyframe when nothing is selected. */
    std::vector<int> selectionOrCurrent() const;

    // Edits on the selection, for the context menu and the actions; refusals go to editRefused.
    void insertKeyframe(int frame);
    void deleteSelected();
    void duplicateSelected();
    void setSelectedInterpolation(Interpolation interpolation);

signals:
    void selectionChanged();
    /** The zoom or the scroll changed: maxScroll(), scroll() and the visible width. */
    void scrollChanged();
    /** An edit core refused, with its message (for the status bar). */
    void editRefused(const QString &message);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    bool event(QEvent *event) override;

private:
    enum class Drag { None, Scrub, Keys, RubberBand };

    void paintBackground(QPainter &p) const;
    void paintRuler(QPainter &p) const;
    void paintSegments(QPainter &p) const;
    void paintContacts(QPainter &p) const;
    void paintKeys(QPainter &p) const;
    void paintCursor(QPainter &p) const;
    void paintRubberBand(QPainter &p) const;

    /** Where the bar of a limb held planted between two keys is drawn (empty if off the keys). */
    QRectF contactBar(const LimbLock &lock) const;
    /** The tooltip of the contact bar under pos, or "". */
    QString contactTip(QPointF pos) const;

    /** The keyframe whose marker is under pos, or -1. */
    int keyAt(QPointF pos) const;
    void pressKey(int frame, Qt::KeyboardModifiers mods);
    void dragKeys(double x);
    void updateRubberBand(QPointF pos);
    void scrubTo(double x);
    void ensureVisible(int frame);
    /** Re-applies the fit (when fitting) and the scroll's bounds after a resize or a new length. */
    void refit();
    void report(const QString &message);
    void onKeyframeMoved(int from, int to);
    void pruneSelection();

    Document *mDocument;
    double mPixelsPerFrame = 14;
    double mScroll = 0; ///< pixels scrolled right
    bool mFit = true;   ///< the zoom follows the width: the whole sequence is shown
    std::set<int> mSelection;
    int mAnchor = -1; ///< Shift + click selects from here

    Drag mDrag = Drag::None;
    QPointF mPressPos;
    int mDragFrame = 0;   ///< frame under the mouse where the key drag started
    int mDragApplied = 0; ///< frames the selection has moved so far in this drag
    int mDragId = 0;
    QRectF mRubberBand;
};

} // namespace linea
