#pragma once
// The drawing tool's state: which body line a new stroke uses, secondary mode, the hovered line.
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

private:
    QString mBodyLine = QStringLiteral("auto");
    bool mSecondary = false;
    QString mHovered;
};

} // namespace linea
