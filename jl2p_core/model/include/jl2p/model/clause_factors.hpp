// A clause's attributes as the plan model's separate factors: the parser's heads
// (command_parser.hpp) and the plan's condition one-hots (motion_plan.hpp) are one class per
// value of each factor, their sizes taken from the enums of jl2p/data/meaning.hpp. A model file
// records these counts (model_file.hpp), so that a model of another layout is refused by name.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "jl2p/data/meaning.hpp"

namespace jl2p::model {

// The classes of the enums meaning.hpp gives no count of (the first class is kNone).
inline constexpr int kSpeedCount = 4;     // none, slow, normal, fast
inline constexpr int kSideCount = 4;      // none, left, right, both
inline constexpr int kRotationCount = 3;  // none, clockwise, counterclockwise
// The angles a factor class stands for, degrees (0: none).
inline constexpr std::array<double, 4> kAngleClasses = {0, 90, 180, 360};

// Each count is its enum's last value + 1: a value added to an enum without its count fails here.
static_assert(static_cast<int>(Action::kLook) + 1 == kActionCount);
static_assert(static_cast<int>(Direction::kOut) + 1 == kDirectionCount);
static_assert(static_cast<int>(Speed::kFast) + 1 == kSpeedCount);
static_assert(static_cast<int>(Side::kBoth) + 1 == kSideCount);
static_assert(static_cast<int>(Rotation::kCounterClockwise) + 1 == kRotationCount);
static_assert(static_cast<int>(Manner::kKnees) + 1 == kMannerCount);

// The factors, in the order of the parser's heads and of a clause's condition rows.
enum class ClauseFactor { kAction, kDirection, kSpeed, kSide, kRotation, kAngle, kManner };
inline constexpr std::size_t kClauseFactorCount = 7;
inline constexpr std::array<int, kClauseFactorCount> kFactorClasses = {
    kActionCount, kDirectionCount, kSpeedCount,
    kSideCount,   kRotationCount,  static_cast<int>(kAngleClasses.size()),
    kMannerCount};
// The plural a message names a factor's classes by: "actions", "directions", ... "manners".
inline constexpr std::array<const char*, kClauseFactorCount> kFactorNames = {
    "actions", "directions", "speeds", "sides", "rotations", "angles", "manners"};

// The class of a clause's factor, 0..kFactorClasses[factor] - 1; -1 for an angle that is none
// of kAngleClasses.
int factor_class(const Clause& clause, ClauseFactor factor);
// Sets the factor of `clause` to class `value` (0..kFactorClasses[factor] - 1; std::logic_error
// otherwise).
void set_factor_class(Clause& clause, ClauseFactor factor, int value);

// "14 actions, 6 directions and no manner; this jl2p knows 28 actions, 9 directions and 7
// manners": the factors whose class counts in `recorded` differ from kFactorClasses (a count of
// at most 1, the none class alone, is "no ..."); empty when none does.
std::string factor_counts_difference(const std::array<int, kClauseFactorCount>& recorded);

}  // namespace jl2p::model
