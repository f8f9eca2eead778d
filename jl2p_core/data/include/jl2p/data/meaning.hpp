// The structured meaning of a motion description: what the motion-language corpus stores as
// ground truth for every synthetic sample, and what the command-following checker verifies.
//
// A meaning is one to three clauses ("walks forward, then turns around"), in the order they
// are done. Each clause has an action and the attributes that action takes; an attribute that
// the sentence does not state is kNone / 0 and is not checked.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jl2p {

enum class Action {
  kStand,      // stand still; duration
  kWalk,       // direction (forward, backward, left, right, in place), speed, count = steps;
               // duration
  kJog,        // direction (forward, backward, in place), speed, count = steps; duration
  kRun,        // direction (forward, backward), speed, count = steps; duration
  kTurn,       // direction (left/right), angle_deg (90 or 180)
  kCircle,     // walk along a circle: rotation (cw/ccw), angle_deg (90, 180, 360)
  kJump,       // direction (in place or forward), count = jumps
  kHop,        // side = the leg hopped on, count = hops
  kWave,       // side = hand(s), count = waves; duration
  kRaiseArms,  // side = arm(s); duration = how long they are held up
  kKick,       // side = foot
  kSquat,      // duration = how long the squat is held
  kKneel,      // duration = how long the kneel is held
  kBow,        // duration = how long the bow is held
  // Arm, trunk and head actions (issue 30). The hand or trunk is what the checker sees.
  kPoint,    // side = hand; direction (forward, left, right, up, down) = where the arm points
  kReach,    // side = hand(s); direction (forward, up, down) = where the hand(s) reach to
  kPickUp,   // manner = where from (floor, table): bend or lean, reach, grasp, lift, stand
  kLift,     // an object with both hands; manner = where from (floor, table)
  kWipe,     // side = hand, manner = pattern (back and forth, circles), count = strokes;
             // duration = how long the hand wipes
  kThrow,    // side = hand, manner = style (overarm, underarm)
  kPunch,    // side = hand (both: alternating), count = punches
  kClap,     // count = claps
  kStretch,  // direction (up: arms overhead, out: arms to the sides); duration = held
  kBend,     // bend forward at the waist; duration = how long it is held
  kSit,      // sit down (on a seat behind); duration = how long seated
  kStandUp,  // stand up: from a seat, the knees or the floor (manner; the clause starts low)
  kNod,      // count = nods (head pitch)
  kLook,     // direction (left, right: the head and shoulders turn; up, down: the head)
};
// The families of the actions issue 30 added, which their own files animate and check: the
// arm and head actions (point, reach, wipe, throw, punch, clap, stretch, nod, look) and the
// trunk actions (pick up, lift, bend, sit, stand up).
bool is_arm_or_head_action(Action action);
bool is_trunk_action(Action action);
// Shaking the head is not an action: the 21-joint skeleton has one head point straight above
// the neck, so a turn of the head about the vertical moves no joint (docs/data.md).
inline constexpr int kActionCount = 28;

// Where: locomotion's direction (in place: stepping or jumps on the spot), and where an arm
// points or reaches, a stretch goes (out: to the sides) or the head looks.
enum class Direction { kNone, kForward, kBackward, kLeft, kRight, kInPlace, kUp, kDown, kOut };
inline constexpr int kDirectionCount = 9;
enum class Speed { kNone, kSlow, kNormal, kFast };
enum class Side { kNone, kLeft, kRight, kBoth };
enum class Rotation { kNone, kClockwise, kCounterClockwise };  // seen from above, y up
// How an action is done, one attribute for the four actions that have one. In the notation
// its key names the kind: from=floor|table (pick up, lift), pattern=back_and_forth|circles
// (wipe), style=overarm|underarm (throw), from=knees|floor (stand up from kneeling or from lying
// on the floor; unstated, a stand up rises from the posture before it, clause_defaults.hpp).
enum class Manner { kNone, kFloor, kTable, kBackAndForth, kCircles, kOverarm, kUnderarm, kKnees };
inline constexpr int kMannerCount = 8;

struct Clause {
  Action action = Action::kStand;
  Direction direction = Direction::kNone;
  Speed speed = Speed::kNone;
  int count = 0;  // steps, jumps, hops or waves; 0 = not stated
  Side side = Side::kNone;
  double angle_deg = 0;  // turn angle or the part of a circle walked; 0 = not stated
  Rotation rotation = Rotation::kNone;
  // How long the clause lasts, s; 0 = not stated. What is measured (clause_duration_s in
  // checker.hpp): the feet's stepping for locomotion, the hand or arm up for a wave or a
  // raise, the body lowered for a squat, kneel or sit, the torso bent for a bow or a bend,
  // the hand wiping for a wipe, the arms out for a stretch, the whole clause for standing.
  double duration_s = 0;
  Manner manner = Manner::kNone;

  bool operator==(const Clause&) const = default;
};

// Whether `action` is done in `manner` (kNone: any action): from=floor|table a pick up or a
// lift, from=knees|floor a stand up, a pattern a wipe, a style a throw. The notation refuses
// another pairing.
bool manner_fits(Action action, Manner manner);

// The clauses that may state a duration (kStand, kWalk, kJog, kRun, kWave, kRaiseArms,
// kSquat, kKneel, kBow, kWipe, kStretch, kBend, kSit), and the longest duration a clause may
// have.
bool takes_duration(Action action);
inline constexpr double kMaxClauseSeconds = 600;
// The most clauses a meaning has.
inline constexpr std::size_t kMaxClauses = 3;

struct Meaning {
  std::vector<Clause> clauses;
  bool operator==(const Meaning&) const = default;
};

// What a motion does, clause by clause: every attribute as animated (a count as made, a
// duration as measured), and the frames of each clause, [begin, end) at the motion's rate, in
// order and apart (idle frames may lie before, between and after them).
struct ClauseFrames {
  int begin = 0, end = 0;
  bool operator==(const ClauseFrames&) const = default;
};
struct Performance {
  Meaning meaning;
  std::vector<ClauseFrames> frames;  // one per clause
  bool operator==(const Performance&) const = default;
};

// The meaning of the motion's mirror image (left and right swapped: sides, directions and
// turns; clockwise and counterclockwise swapped). Its own inverse.
Meaning mirrored(const Meaning& meaning);
Performance mirrored(const Performance& performance);
// The sentence with its side and rotation words swapped as mirrored() swaps the meaning:
// left/right, leftward(s)/rightward(s), clockwise/counterclockwise (counter clockwise,
// counter-clockwise, anticlockwise and anti-clockwise become clockwise). Case and every other
// character are kept.
std::string mirrored_sentence(std::string_view sentence);

// Lower-case names used in files: "walk", "forward", "slow", "left", "clockwise", ...
std::string_view action_name(Action action);
std::string_view direction_name(Direction direction);
std::string_view speed_name(Speed speed);
std::string_view side_name(Side side);
std::string_view rotation_name(Rotation rotation);
std::string_view manner_name(Manner manner);  // "floor", "back_and_forth", "overarm", ...
// The notation's key of a manner: "from", "pattern" or "style".
std::string_view manner_key(Manner manner);
// Inverse of the above; nothing for an unknown name.
std::optional<Action> parse_action(std::string_view name);
std::optional<Direction> parse_direction(std::string_view name);
std::optional<Speed> parse_speed(std::string_view name);
std::optional<Side> parse_side(std::string_view name);
std::optional<Rotation> parse_rotation(std::string_view name);
std::optional<Manner> parse_manner(std::string_view name);

// A compact text form, "walk dir=forward speed=slow count=4; turn dir=left angle=180",
// "wave side=right seconds=2.5", "wipe side=left count=3 pattern=circles".
std::string describe(const Meaning& meaning);
// The inverse of describe(); InputError naming `where` and the word for an unknown action,
// key or value (a manner under another kind's key, "style=floor"), a count outside 0..1000, an
// angle or duration that is not a number in range, or more than kMaxClauses clauses.
Meaning parse_description(std::string_view text, const std::string& where);

}  // namespace jl2p
