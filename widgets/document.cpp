#include "document.h"

#include "commands/addkeyframecommand.h"
#include "commands/addstrokecommand.h"
#include "commands/changecharactercommand.h"
#include "commands/duplicatekeyframecommand.h"
#include "commands/editcommand.h"
#include "commands/keyframeposecommand.h"
#include "commands/movekeyframescommand.h"
#include "commands/removekeyframescommand.h"
#include "commands/removelaststrokecommand.h"
#include "commands/setfpscommand.h"
#include "commands/pinjointcommand.h"
#include "commands/setfloorcommand.h"
#include "commands/setinterpolationcommand.h"
#include "commands/setreferenceimagecommand.h"
#include "commands/setsequencelengthcommand.h"
#include "commands/setshotcameracommand.h"

#include "anim/breakdown.h"
#include "anim/contacts.h"
#include "anim/keyframeops.h"
#include "anim/mirrorpose.h"
#include "anim/pinops.h"
#include "anim/poseops.h"
#include "anim/posedata.h"
#include "anim/sampler.h"
#include "anim/strokeops.h"

#include "coremessages.h"

#include <QUndoStack>

#include <algorithm>

namespace linea {

Document::Document(QObject *parent) : QObject(parent), mUndoStack(new QUndoStack(this))
{
}

Document::~Document() = default;

void Document::setCharacter(Character character)
{
    mCharacter = std::make_unique<Character>(std::move(character));
    mCharacterMapping.reset();
    mProject.character = mCharacter->spec;
    mPose = Pose::rest(mCharacter->skeleton);
    mBakedValid = false; // baked for the old skeleton
    emit characterChanged();
    emit poseChanged();
}

void Document::resetProject(Project project, Character character, const QString &filePath)
{
    mUndoStack->clear(); // the commands point into the old project
    mProject = std::move(project);
    mCharacter = std::make_unique<Character>(std::move(character));
    mCharacterMapping.reset();
    mBakedValid = false;
    mCurrentFrame = 0;
    setFilePath(filePath);
    emit characterChanged();
    emit currentFrameChanged(0);
    projectEdited();
    mUndoStack->setClean();
    emit projectReset();
}

void Document::setFilePath(const QString &filePath)
{
    if (filePath == mFilePath)
        return;
    mFilePath = filePath;
    emit filePathChanged(filePath);
}

void Document::setPose(Pose pose)
{
    mPose = std::move(pose);
    emit poseChanged();
}

void Document::setCurrentFrame(int frame)
{
    frame = std::clamp(frame, 0, std::max(mProject.length - 1, 0));
    if (frame == mCurrentFrame)
        return;
    mCurrentFrame = frame;
    emit currentFrameChanged(frame);
    updatePose(); // the project did not change: sample the cached sequence, no rebake
    emit poseChanged();
}

QString Document::addStroke(Stroke stroke)
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    const QString refused = pushEdit(new AddStrokeCommand(this, mCurrentFrame, std::move(stroke)));
    if (refused.isEmpty())
        emit strokeAdded(mCurrentFrame);
    return refused;
}

QString Document::pushEdit(QUndoCommand *command)
{
    mLastRefusal.clear();
    if (auto *edit = dynamic_cast<EditCommand *>(command)) {
        // Apply it first: a refused edit is dropped here, before push() would discard redo history.
        edit->redo();
        if (edit->isObsolete()) {
            delete edit;
            return mLastRefusal;
        }
        edit->markApplied();
    }
    // push() runs redo() (skipped for an applied EditCommand); an obsolete command is dropped.
    mUndoStack->push(command);
    return mLastRefusal;
}

QString Document::removeLastStroke()
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    return pushEdit(new RemoveLastStrokeCommand(this, mCurrentFrame));
}

Keyframe Document::keyframeFor(int frame) const
{
    Keyframe key;
    key.frame = frame;
    if (mCharacter) {
        const Pose pose = poseAt(frame);
        key.pose = toPoseData(mCharacter->skeleton, pose);
        key.contacts = plantedContacts(*mCharacter, pose, kContactTolerance); // for the foot lock
    }
    return key;
}

QString Document::addKeyframe(int frame)
{
    return pushEdit(new AddKeyframeCommand(this, keyframeFor(frame)));
}

QString Document::removeKeyframes(std::vector<int> frames)
{
    if (frames.empty())
        return tr("Select a keyframe first.");
    return pushEdit(new RemoveKeyframesCommand(this, std::move(frames)));
}

QString Document::moveKeyframes(std::vector<int> frames, int delta, int dragId)
{
    if (frames.empty())
        return tr("Select a keyframe first.");
    return pushEdit(new MoveKeyframesCommand(this, std::move(frames), delta, dragId));
}

QString Document::duplicateKeyframe(int from, int to)
{
    return pushEdit(new DuplicateKeyframeCommand(this, from, to));
}

QString Document::setInterpolation(std::vector<int> frames, Interpolation interpolation)
{
    if (frames.empty())
        return tr("Select a keyframe first.");
    return pushEdit(new SetInterpolationCommand(this, std::move(frames), interpolation));
}

QString Document::setSequenceLength(int length)
{
    return pushEdit(new SetSequenceLengthCommand(this, length));
}

QString Document::setFps(double fps)
{
    return pushEdit(new SetFpsCommand(this, fps));
}

QString Document::setReferenceImage(ReferenceImage image)
{
    return pushEdit(new SetReferenceImageCommand(this, std::move(image)));
}

QString Document::removeReferenceImage(std::optional<int> frame)
{
    return pushEdit(SetReferenceImageCommand::clear(this, frame));
}

QString Document::changeCharacter(Character character, std::map<std::string, std::string> humanoidOverride)
{
    QString error;
    auto command = ChangeCharacterCommand::create(this, std::move(character), std::move(humanoidOverride), &error);
    if (!command)
        return error.isEmpty() ? tr("The character could not be changed.") : error;
    return pushEdit(command.release());
}

void Document::markSaved(const QString &filePath, std::string characterSpec)
{
    mProject.character = std::move(characterSpec);
    setFilePath(filePath);
    mUndoStack->setClean();
}

QString Document::togglePin(const std::string &joint)
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    const int j = mCharacter->skeleton.find(joint);
    if (j < 0)
        return tr("The character has no joint %1.").arg(QString::fromStdString(joint));
    const Keyframe *key = keyframeAt(mProject, mCurrentFrame);
    if (key && findPin(key->pins, joint))
        return pushEdit(PinJointCommand::unpin(this, mCurrentFrame, joint));
    const JointPin pin{joint, worldPositions(mCharacter->skeleton, poseAt(mCurrentFrame))[j]};
    return pushEdit(PinJointCommand::pin(this, keyframeFor(mCurrentFrame), pin));
}

QString Document::setFloorLimit(bool floor)
{
    return pushEdit(new SetFloorCommand(this, floor));
}

QString Document::setShotCamera(std::optional<ShotCamera> shot)
{
    return pushEdit(new SetShotCameraCommand(this, std::move(shot)));
}

QString Document::pastePose(const PoseData &data, bool mirrored)
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    const int frame = mCurrentFrame;
    const Character *character = mCharacter.get();
    Pose pose = toPose(character->skeleton, data);
    if (mirrored)
        pose = linea::mirrorPose(*character, pose);
    const PoseSource source = mirrored ? PoseSource::PasteMirrored : PoseSource::Paste;
    const QString text = mirrored ? tr("Paste Mirrored Pose on Frame %1").arg(frame)
                                  : tr("Paste Pose on Frame %1").arg(frame);
    return pushEdit(new KeyframePoseCommand(
        this, frame,
        [character, frame, pose, source](Project &p) { return setKeyframePose(p, *character, frame, pose, source); },
        text));
}

QString Document::mirrorPose()
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    const int frame = mCurrentFrame;
    const Character *character = mCharacter.get();
    const MirrorMap map = mirrorMap(character->skeleton, character->humanoid);
    const Pose pose = linea::mirrorPose(character->skeleton, map, poseAt(frame));
    return pushEdit(new KeyframePoseCommand(
        this, frame,
        [character, frame, pose, partner = map.partner](Project &p) {
            return setKeyframePose(p, *character, frame, pose, PoseSource::Mirror, &partner);
        },
        tr("Mirror Pose on Frame %1").arg(frame)));
}

QString Document::insertBreakdown(double favour)
{
    if (!mCharacter)
        return tr("There is no character to pose.");
    const int frame = mCurrentFrame;
    const Character *character = mCharacter.get();
    //: %1 is the favour in percent (how far towards the next key), %2 the frame
    const QString text = tr("Insert %1 % Breakdown on Frame %2").arg(std::lround(favour * 100)).arg(frame);
    return pushEdit(new KeyframePoseCommand(
        this, frame, [character, frame, favour](Project &p) { return linea::insertBreakdown(p, *character, frame, favour); },
        text));
}

QString Document::setBreakdown(int frame, bool breakdown)
{
    const QString text = breakdown ? tr("Mark Frame %1 as Breakdown").arg(frame) : tr("Mark Frame %1 as Key").arg(frame);
    return pushEdit(new KeyframePoseCommand(
        this, frame,
        [frame, breakdown](Project &p) -> Expected<int> {
            if (auto old = setKeyframeBreakdown(p, frame, breakdown); !old)
                return old.error();
            return findKeyframe(p, frame);
        },
        text));
}

std::optional<Pose> Document::breakdownPreview(double favour, QString *error) const
{
    if (!mCharacter)
        return std::nullopt;
    auto pose = breakdownPose(mProject, *mCharacter, mCurrentFrame, favour);
    if (!pose) {
        if (error)
            *error = coreMessage(pose.message());
        return std::nullopt;
    }
    return *pose;
}

std::vector<JointPin> Document::currentPins() const
{
    const Keyframe *key = keyframeAt(mProject, mCurrentFrame);
    return key ? key->pins : std::vector<JointPin>();
}

std::vector<LimbLock> Document::limbLocks() const
{
    const BakedSequence *sequence = bakedSequence();
    return sequence ? sequence->limbLocks() : std::vector<LimbLock>();
}

int Document::previousKeyframe(int frame) const
{
    int found = -1;
    for (const Keyframe &key : mProject.keyframes)
        if (key.frame < frame)
            found = key.frame;
    return found;
}

int Document::nextKeyframe(int frame) const
{
    for (const Keyframe &key : mProject.keyframes)
        if (key.frame > frame)
            return key.frame;
    return -1;
}

const BakedSequence *Document::bakedSequence() const
{
    if (!mBakedValid && mCharacter) {
        auto baked = bakeProject(*mCharacter, mProject, nullptr);
        mBaked = baked ? std::optional<BakedSequence>(std::move(*baked)) : std::nullopt;
        mBakedValid = true;
    }
    return mBaked ? &*mBaked : nullptr;
}

Pose Document::poseAt(int frame) const
{
    if (!mCharacter)
        return {};
    const Skeleton &sk = mCharacter->skeleton;
    if (const int index = findKeyframe(mProject, frame); index >= 0)
        return keyframeFinalPose(mProject, sk, index);
    if (const BakedSequence *sequence = bakedSequence())
        return samplePose(*sequence, frame);
    return Pose::rest(sk);
}

void Document::updatePose()
{
    if (mCharacter)
        mPose = poseAt(mCurrentFrame);
}

void Document::projectEdited()
{
    mBakedValid = false;
    if (mCurrentFrame >= mProject.length) { // a shorter sequence: stay inside it
        mCurrentFrame = std::max(mProject.length - 1, 0);
        emit currentFrameChanged(mCurrentFrame);
    }
    updatePose();
    emit projectChanged();
    emit poseChanged();
}

std::unique_ptr<Character> Document::exchangeCharacter(std::unique_ptr<Character> character,
                                                       std::optional<WorldMapping> mapping)
{
    std::swap(mCharacter, character);
    mCharacterMapping = mapping;
    mBakedValid = false; // baked for the other rig
    mPose = mCharacter ? Pose::rest(mCharacter->skeleton) : Pose{}; // never a pose of the other rig
    emit characterChanged();
    projectEdited();
    return character;
}

} // namespace linea
