#pragma once
// The drawing tool's state: which body line a new stroke uses (and whether it stays picked),
// secondary mode, the hovered line.
// UI state only (not document data, not undoable): the body-line panel and the toolbar set it,
// the canvas reads it when a stroke starts and highlights the hovered line.

#include <QObject>
#include <QString>

namespace linea {

class SketchTool : public QObject
{
    Q_OBJECT

public:
    explicit SketchTool(QObject *parent = nullptr) : QObject(parent) {}

    /** "auto" or a body-line id (docs/conventions.md), used by the next stroke. */
    QString bodyLine() const { return mBodyLine; }
    /**
     * Locked: a picked body line stays for every stroke. Unlocked (the default), a picked line
     * applies to the next stroke only, then the tool goes back to Auto (strokeApplied()).
     */
    bool bodyLineLocked() const { return mLocked; }
    /** True: strokes are secondary lines (as with Shift held). */
    bool secondary() const { return mSecondary; }
    /** The body line the pointer is over in the panel, or empty: the canvas highlights it. */
    QString hoveredBodyLine() const { return mHovered; }

public slots:
    void setBodyLine(const QString &id)
    {
        if (id == mBodyLine)
            return;
        mBodyLine = id.isEmpty() ? QStringLiteral("auto") : id;
        emit changed();
    }
    void setBodyLineLocked(bool locked)
    {
        if (locked == mLocked)
            return;
        mLocked = locked;
        emit lockedChanged(locked);
        emit changed();
    }
    /** A stroke was drawn and solved with the current line: an unlocked pick returns to Auto. */
    void strokeApplied()
    {
        if (!mLocked)
            setBodyLine(QStringLiteral("auto"));
    }
    void setSecondary(bool on)
    {
        if (on == mSecondary)
            return;
        mSecondary = on;
        emit secondaryChanged(on);
        emit changed();
    }
    void setHoveredBodyLine(const QString &id)
    {
        if (id == mHovered)
            return;
        mHovered = id;
        emit changed();
    }

signals:
    void changed();
    void secondaryChanged(bool on);
    void lockedChanged(bool locked);

private:
    QString mBodyLine = QStringLiteral("auto");
    bool mLocked = false;
    bool mSecondary = false;
    QString mHovered;
};

} // namespace linea
