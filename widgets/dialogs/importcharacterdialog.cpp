#include "importcharacterdialog.h"

#include "coremessages.h"
#include "panels/bodylinenames.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>

namespace linea {

ImportCharacterDialog::ImportCharacterDialog(const QString &path, QWidget *parent)
    : ImportCharacterDialog(path, importCharacter(QFileInfo(path).absoluteFilePath().toStdString()), parent)
{
}

ImportCharacterDialog::ImportCharacterDialog(const QString &path, Expected<Character> imported, QWidget *parent)
    : QDialog(parent), mPath(QFileInfo(path).absoluteFilePath()), mSummary(new QLabel(this)),
      mError(new QLabel(this)), mButtons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setWindowTitle(tr("Import Character"));
    auto *layout = new QVBoxLayout(this);
    auto *file = new QLabel(tr("File: %1").arg(QFileInfo(mPath).fileName()), this);
    file->setToolTip(mPath);
    layout->addWidget(file);
    layout->addWidget(mSummary);
    auto *form = new QWidget(this);
    layout->addWidget(form);
    mError->setWordWrap(true);
    mError->setStyleSheet(QStringLiteral("color: #c62828;"));
    layout->addWidget(mError);
    layout->addWidget(mButtons);
    connect(mButtons, &QDialogButtonBox::accepted, this, &ImportCharacterDialog::accept);
    connect(mButtons, &QDialogButtonBox::rejected, this, &ImportCharacterDialog::reject);

    if (!imported) {
        form->hide();
        showError(tr("This file cannot be used as a character:\n%1").arg(coreMessage(imported.message())));
        return;
    }
    mImported = std::move(imported.value());
    buildCombos(form);
    validate();
}

QString ImportCharacterDialog::errorText() const
{
    return mError->text();
}

QComboBox *ImportCharacterDialog::jointCombo(const std::string &key) const
{
    for (int k = 0; k < kKeyCount; ++k)
        if (keyId(k) == key)
            return mCombos[k];
    return nullptr;
}

std::string ImportCharacterDialog::keyId(int key)
{
    return key == 0 ? std::string("root") : extremityId(static_cast<Extremity>(key - 1));
}

QString ImportCharacterDialog::keyName(int key) const
{
    return key == 0 ? tr("Root") : extremityName(static_cast<Extremity>(key - 1));
}

int ImportCharacterDialog::foundJoint(int key) const
{
    if (!mImported || !mImported->humanoid)
        return -1;
    return key == 0 ? mImported->humanoid->root : mImported->humanoid->extremities[key - 1];
}

void ImportCharacterDialog::buildCombos(QWidget *form)
{
    auto *layout = new QFormLayout(form);
    layout->setContentsMargins(0, 0, 0, 0);
    const Skeleton &skeleton = mImported->skeleton;
    for (int k = 0; k < kKeyCount; ++k) {
        auto *combo = new QComboBox(form);
        combo->addItem(tr("(none)"), QString());
        for (const std::string &name : skeleton.names)
            combo->addItem(QString::fromStdString(name), QString::fromStdString(name));
        combo->setCurrentIndex(foundJoint(k) + 1); // joint i is item i + 1
        combo->setObjectName(QString::fromStdString(keyId(k)));
        connect(combo, &QComboBox::currentIndexChanged, this, &ImportCharacterDialog::validate);
        layout->addRow(keyName(k), combo);
        mCombos[k] = combo;
        if (k > 0) {
            auto *riders = new QLabel(form);
            riders->setWordWrap(true);
            riders->setObjectName(QString::fromStdString(keyId(k) + "_riders"));
            riders->setStyleSheet(QStringLiteral("color: palette(mid);"));
            layout->addRow(QString(), riders);
            mRiders[k] = riders;
        }
    }
}

QString ImportCharacterDialog::ridersText(const std::string &key) const
{
    for (int k = 1; k < kKeyCount; ++k)
        if (keyId(k) == key && mRiders[k])
            return mRiders[k]->text();
    return {};
}

void ImportCharacterDialog::showRiders()
{
    const Skeleton &skeleton = mImported->skeleton;
    for (int k = 1; k < kKeyCount; ++k) {
        const int joint = mCombos[k]->currentIndex() - 1;
        const std::vector<int> riders =
            joint >= 0 ? extremityRiders(skeleton, joint, static_cast<Extremity>(k - 1)) : std::vector<int>{};
        // Strokes never bend these: they keep their pose relative to the extremity (issue 26).
        constexpr size_t kShown = 6;
        QStringList shown;
        for (size_t i = 0; i < riders.size() && i < kShown; ++i)
            shown << QString::fromStdString(skeleton.names[riders[i]]);
        QString text;
        if (riders.size() > kShown)
            text = tr("Rides with it: %1 and %n more", nullptr, int(riders.size() - kShown)).arg(shown.join(QStringLiteral(", ")));
        else if (!riders.empty())
            text = tr("Rides with it: %1").arg(shown.join(QStringLiteral(", ")));
        mRiders[k]->setText(text);
        mRiders[k]->setVisible(!text.isEmpty());
    }
}

ImportCharacterDialog::HumanoidOverride ImportCharacterDialog::humanoidOverride() const
{
    HumanoidOverride chosen;
    for (int k = 0; k < kKeyCount; ++k) {
        if (!mCombos[k] || mCombos[k]->currentIndex() - 1 == foundJoint(k))
            continue;
        const QString name = mCombos[k]->currentData().toString();
        if (!name.isEmpty())
            chosen[keyId(k)] = name.toStdString();
    }
    return chosen;
}

void ImportCharacterDialog::validate()
{
    showRiders();
    const int joints = mImported->skeleton.size();
    for (int k = 0; k < kKeyCount; ++k) {
        if (mCombos[k]->currentIndex() == 0 && foundJoint(k) >= 0) {
            showError(tr("Choose a joint for %1.").arg(keyName(k)));
            return;
        }
    }
    const HumanoidOverride chosen = humanoidOverride();
    if (chosen.empty()) {
        mSummary->setText(mImported->humanoid
                              ? tr("%n joints; a humanoid: the ten body lines of the paper.", nullptr, joints)
                              : tr("%n joints; not a humanoid: strokes pose its leaf-to-leaf lines. Choose the "
                                   "root and the five extremities to pose it as a humanoid.",
                                   nullptr, joints));
        showError({});
        return;
    }
    Expected<HumanoidMap> map = applyHumanoidOverride(mImported->skeleton, mImported->humanoid, chosen);
    if (!map) {
        showError(coreMessage(map.message()));
        return;
    }
    mSummary->setText(tr("%n joints; a humanoid with your corrections.", nullptr, joints));
    showError({});
}

void ImportCharacterDialog::showError(const QString &message)
{
    mError->setText(message);
    mError->setVisible(!message.isEmpty());
    mButtons->button(QDialogButtonBox::Ok)->setEnabled(message.isEmpty() && mImported.has_value());
}

void ImportCharacterDialog::accept()
{
    if (!mImported || !mButtons->button(QDialogButtonBox::Ok)->isEnabled())
        return; // a file that did not load, or a choice validate() refused
    // Loaded again the way a project load does, so the character matches after save and reopen.
    Expected<Character> character = loadCharacter(mPath.toStdString(), {}, humanoidOverride());
    if (!character) {
        showError(coreMessage(character.message()));
        return;
    }
    mResult = std::move(character.value());
    QDialog::accept();
}

} // namespace linea
