#pragma once
// dialogs/: modal dialogs of the application. Importing a rig as the project's character.

#include "character/character.h"

#include <QDialog>
#include <QString>

#include <array>
#include <map>
#include <optional>
#include <string>

class QComboBox;
class QDialogButtonBox;
class QLabel;

namespace linea {

/**
 * Loads a rig file as core does (BVH, FBX, glTF, Collada, ...), shows the root and the five
 * extremities found, each in a combo box of the skeleton's joints so the user can correct one,
 * and explains a file that does not load. OK is enabled only when the choice gives a character.
 */
class ImportCharacterDialog : public QDialog
{
    Q_OBJECT

public:
    using HumanoidOverride = std::map<std::string, std::string>;

    /** Imports `path` here, on the GUI thread (tests; the app imports with progress first). */
    explicit ImportCharacterDialog(const QString &path, QWidget *parent = nullptr);
    /** Shows what an import of `path` gave: the rig to check, or why it failed. */
    ImportCharacterDialog(const QString &path, Expected<Character> imported, QWidget *parent = nullptr);

    /** The problem shown to the user (a file that does not load, a bad choice), or empty. */
    QString errorText() const;
    /** "root", "head", "left_hand", ...: the combo box of that key, or nullptr. */
    QComboBox *jointCombo(const std::string &key) const;
    /** The text under an extremity's combo box: what rides with it, or empty. */
    QString ridersText(const std::string &key) const;
    /** The choices that differ from what was found: what the project keeps (Project::humanoid). */
    HumanoidOverride humanoidOverride() const;
    /** After accept(): the character with the override applied, spec = the absolute path. */
    Character takeCharacter() { return std::move(*mResult); }

public slots:
    void accept() override;

private:
    static constexpr int kKeyCount = 1 + kExtremityCount; ///< root, then the extremities in order

    static std::string keyId(int key);
    QString keyName(int key) const;
    int foundJoint(int key) const;
    void buildCombos(QWidget *form);
    void validate();
    /** Under each extremity: the joints that ride with the one chosen (a face, fingers, toes). */
    void showRiders();
    void showError(const QString &message);

    QString mPath;
    std::optional<Character> mImported; ///< as found, without override; nullopt when it failed
    std::optional<Character> mResult;
    std::array<QComboBox *, kKeyCount> mCombos{};
    std::array<QLabel *, kKeyCount> mRiders{}; ///< none for the root
    QLabel *mSummary;
    QLabel *mError;
    QDialogButtonBox *mButtons;
};

} // namespace linea
