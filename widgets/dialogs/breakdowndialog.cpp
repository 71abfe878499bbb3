#include "breakdowndialog.h"

#include <QDialogButtonBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace linea {

BreakdownDialog::BreakdownDialog(int previousFrame, int nextFrame, int frame, double favour, QWidget *parent)
    : QDialog(parent), mSlider(new QSlider(Qt::Horizontal, this)), mPercent(new QSpinBox(this))
{
    setObjectName(QStringLiteral("breakdownDialog"));
    setWindowTitle(tr("Insert Breakdown"));
    auto *layout = new QVBoxLayout(this);
    auto *about = new QLabel(tr("A breakdown on frame %1, between the keys on frames %2 and %3. "
                                "0 % is the pose of frame %2, 100 % that of frame %3.")
                                 .arg(frame)
                                 .arg(previousFrame)
                                 .arg(nextFrame),
                             this);
    about->setWordWrap(true);
    layout->addWidget(about);
    auto *row = new QGridLayout;
    row->addWidget(new QLabel(tr("Frame %1").arg(previousFrame), this), 0, 0);
    mSlider->setRange(0, 100);
    mSlider->setPageStep(25);
    mSlider->setTickInterval(25);
    mSlider->setTickPosition(QSlider::TicksBelow);
    row->addWidget(mSlider, 0, 1);
    row->addWidget(new QLabel(tr("Frame %1").arg(nextFrame), this), 0, 2);
    auto *favourLabel = new QLabel(tr("&Favour:"), this);
    mPercent->setRange(0, 100);
    mPercent->setSuffix(tr(" %"));
    favourLabel->setBuddy(mPercent);
    row->addWidget(favourLabel, 1, 0);
    row->addWidget(mPercent, 1, 1);
    layout->addLayout(row);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mSlider, &QSlider::valueChanged, this, [this](int value) {
        const QSignalBlocker block(mPercent);
        mPercent->setValue(value);
        emit favourChanged(value / 100.0);
    });
    connect(mPercent, &QSpinBox::valueChanged, mSlider, &QSlider::setValue);
    setFavour(favour);
    mSlider->setFocus();
}

double BreakdownDialog::favour() const
{
    return mSlider->value() / 100.0;
}

void BreakdownDialog::setFavour(double favour)
{
    mSlider->setValue(static_cast<int>(std::lround(std::clamp(favour, 0.0, 1.0) * 100)));
    const QSignalBlocker block(mPercent);
    mPercent->setValue(mSlider->value());
}

} // namespace linea
