#pragma once
// dialogs/: Edit > Insert Breakdown's favour slider.

#include <QDialog>

class QLabel;
class QSlider;
class QSpinBox;

namespace linea {

/**
 * The favour of a breakdown, 0 to 100 % of the way from the previous key to the next: a slider
 * and a percentage field kept together, with the two keys' frames at its ends. favourChanged
 * fires as it moves, for a live preview; OK inserts, Cancel leaves the document as it was.
 */
class BreakdownDialog : public QDialog
{
    Q_OBJECT

public:
    BreakdownDialog(int previousFrame, int nextFrame, int frame, double favour, QWidget *parent = nullptr);

    /** 0..1. */
    double favour() const;
    void setFavour(double favour);

signals:
    void favourChanged(double favour);

private:
    QSlider *mSlider;
    QSpinBox *mPercent;
};

} // namespace linea
