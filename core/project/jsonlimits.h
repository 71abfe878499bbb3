#pragma once
// Internal to project/: the limits both JSON readers apply, so that they accept the same texts.

namespace linea::jsonlimits {

/**
 * Arrays and objects inside one another. A project nests 7 deep (keyframes[i].strokes[j].points[k]
 * is the deepest); past this a text is refused while it is read, before anything walks the
 * document recursively (nlohmann's dump, copy and comparison recurse: a file of 100,000 '['
 * then 100,000 ']' parsed fine and then overflowed the stack when its error message was written).
 */
constexpr int kMaxNesting = 200;

/**
 * JSON values (every number, string, literal, array and object, a point's pair and its two
 * coordinates included) in one text. Reading costs at most about 130 bytes of memory a value
 * (34 for a number in an array, 90 for an object member, 130 for a short string; measured with
 * linea-cli info), so this keeps a read under about 2.2 GB plus the text itself, whatever its
 * shape. 100,000 keyframes with a full pose each are 9.5 million values; the 2,000-keyframe
 * bench project (5 strokes of 60 points each) 2.5 million.
 */
constexpr long long kMaxValues = 1ll << 24;

/** Bytes of project text: larger files are refused before they are read. */
constexpr long long kMaxTextBytes = 512ll << 20;

} // namespace linea::jsonlimits
