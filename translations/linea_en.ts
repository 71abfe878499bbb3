<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>MoveKeyframesCommand</name>
    <message numerus="yes">
        <source>Move %n Keyframe(s)</source>
        <translation>
            <numerusform>Move %n Keyframe</numerusform>
            <numerusform>Move %n Keyframes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RemoveKeyframesCommand</name>
    <message numerus="yes">
        <source>Remove %n Keyframe(s)</source>
        <translation>
            <numerusform>Remove %n Keyframe</numerusform>
            <numerusform>Remove %n Keyframes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>SetSequenceLengthCommand</name>
    <message numerus="yes">
        <source>Set Length to %n Frame(s)</source>
        <translation>
            <numerusform>Set Length to %n Frame</numerusform>
            <numerusform>Set Length to %n Frames</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::ExportDialog</name>
    <message numerus="yes">
        <source>Exported %1: %n frame(s) at %2 fps, %3</source>
        <translation>
            <numerusform>Exported %1: %n frame at %2 fps, %3</numerusform>
            <numerusform>Exported %1: %n frames at %2 fps, %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>BVH readers (Maya&apos;s among them) take joint names of letters, digits and _ only, so the file names %n joint(s) differently:</source>
        <translation>
            <numerusform>BVH readers (Maya&apos;s among them) take joint names of letters, digits and _ only, so the file names %n joint differently:</numerusform>
            <numerusform>BVH readers (Maya&apos;s among them) take joint names of letters, digits and _ only, so the file names %n joints differently:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::ImportCharacterDialog</name>
    <message numerus="yes">
        <source>Rides with it: %1 and %n more</source>
        <translation>
            <numerusform>Rides with it: %1 and %n more</numerusform>
            <numerusform>Rides with it: %1 and %n more</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n joints; a humanoid: the ten body lines of the paper.</source>
        <translation>
            <numerusform>%n joint; a humanoid: the ten body lines of the paper.</numerusform>
            <numerusform>%n joints; a humanoid: the ten body lines of the paper.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n joints; not a humanoid: strokes pose its leaf-to-leaf lines. Choose the root and the five extremities to pose it as a humanoid.</source>
        <translation>
            <numerusform>%n joint; not a humanoid: strokes pose its leaf-to-leaf lines. Choose the root and the five extremities to pose it as a humanoid.</numerusform>
            <numerusform>%n joints; not a humanoid: strokes pose its leaf-to-leaf lines. Choose the root and the five extremities to pose it as a humanoid.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n joints; a humanoid with your corrections.</source>
        <translation>
            <numerusform>%n joint; a humanoid with your corrections.</numerusform>
            <numerusform>%n joints; a humanoid with your corrections.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::PoseEdits</name>
    <message numerus="yes">
        <source>Copied the pose of frame %1 (%n joint(s)).</source>
        <translation>
            <numerusform>Copied the pose of frame %1 (%n joint).</numerusform>
            <numerusform>Copied the pose of frame %1 (%n joints).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Mirrored the pose on %1: %n left-right joint pair(s) swapped.</source>
        <translation>
            <numerusform>Mirrored the pose on %1: %n left-right joint pair swapped.</numerusform>
            <numerusform>Mirrored the pose on %1: %n left-right joint pairs swapped.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>linea::TimelinePanel</name>
    <message numerus="yes">
        <source>Frame %1 / 0–%2 (%n frame(s))</source>
        <translation>
            <numerusform>Frame %1 / 0–%2 (%n frame)</numerusform>
            <numerusform>Frame %1 / 0–%2 (%n frames)</numerusform>
        </translation>
    </message>
</context>
</TS>
