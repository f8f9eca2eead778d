// The procedural motion-language corpus: random meanings (what KIT-ML's texts talk about
// most), a sentence in KIT-ML's style for each with many paraphrases, and a motion animated
// from it on a random subject.
//
// Every sample is a pure function of (seed, index), so samples can be made in parallel and
// any one of them remade alone.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <string_view>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/data/held_out.hpp"
#include "jl2p/data/meaning.hpp"

namespace jl2p {

// The share of samples whose meaning has two clauses, unless asked otherwise.
inline constexpr double kTwoClauseShare = 0.15;

// Which actions the meanings draw:
//   kWholeBody  the 14 actions before the arm, trunk and head ones (walk ... bow, stand), in
//               their old shares and by the old draws: the corpora made before those actions
//               existed, byte for byte (what the shipped models were trained on)
//   kAll        also point, reach, pick_up, lift, wipe, throw, punch, clap, stretch, bend, sit,
//               stand_up, nod and look: about 35% of the clauses together (each at least 2%),
//               the whole-body actions keeping their shares relative to one another
// Sequences: once seated (after a sit) a clause is stand_up (three times in four) or an arm or
// head action (can_be_done_seated, clause_defaults.hpp), until stand_up; after a kneel (kAll)
// stand_up from=knees half the time; stand_up is the first clause (the motion starts seated,
// kneeling or lying: 40/35/25%), comes while seated or follows a kneel.
enum class ActionSet { kWholeBody, kAll };
// "whole-body" and "all", for command-line options.
const std::map<std::string, ActionSet>& action_set_names();

// A meaning with every attribute the animation needs chosen (direction, speed, count, side,
// angle, rotation, manner), one clause or (with probability two_clause_share) two.
Meaning sample_full_meaning(std::mt19937_64& rng, double two_clause_share = kTwoClauseShare,
                            ActionSet actions = ActionSet::kAll);
// A meaning of what robot operators ask: one to three clauses (60/28/12%), stepping and jogging
// in place, counts from one, and for the actions that take one a duration in a quarter of the
// clauses (half of the standing ones), with no count then: as many steps, waves or wipe strokes
// as fit.
Meaning sample_command_meaning(std::mt19937_64& rng, ActionSet actions = ActionSet::kAll);

// Which meanings a corpus holds:
//   kClassic   sample_full_meaning (every corpus made before this option)
//   kCommands  sample_command_meaning
enum class MeaningSet { kClassic, kCommands };
// "classic" and "commands", for command-line options.
const std::map<std::string, MeaningSet>& meaning_set_names();

struct Description {
  std::string sentence;
  Meaning stated;  // the attributes the sentence states; the rest are kNone / 0
};

// How the corpus words its sentences.
//   kProcedural  the corpus's own templates (the default, and what every corpus made before
//                this option has).
//   kKit         also the wordings of KIT-ML's training-split annotations, learned from their
//                style (no sentence copied): "performs a kick", "makes a left turn", "for 4
//                steps", "a few steps", "counter clockwise", "after walking forward, ...",
//                "... before turning left"; their surface: lower-case starts, no full stop, a
//                typo in about one sentence in 25 (never in a word that states an attribute).
//   kCommand     commands as robot operators give them: the imperative ("wave your right
//                hand", "take three steps back"), polite forms ("please ...", "could you
//                ..."), durations ("for 2.5 s", "keep walking for ten seconds"), counts in
//                words and digits, and "then", "after that", "followed by", "first ...
//                then", "before you ...", "after ...ing" between up to three clauses.
//   kMixed       each sentence in one of the above (command half of the time).
enum class Phrasing { kProcedural, kKit, kCommand, kMixed };
// "procedural", "kit", "command" and "mixed", for command-line options.
const std::map<std::string, Phrasing>& phrasing_names();

// A sentence for `full`; it may leave attributes unsaid (never the action). Where standing up is
// an action of the corpus (`actions` kAll), a kneel is never worded as getting up again: that is
// said as a stand up of its own.
Description describe_meaning(const Meaning& full, std::mt19937_64& rng,
                             Phrasing phrasing = Phrasing::kProcedural,
                             ActionSet actions = ActionSet::kAll);

struct SynthSample {
  std::string id;        // "s000042"
  Meaning full;          // what the motion does
  Description text;      // what the sentence says (the sample's labels)
  double height_mm = 0;  // the subject
  ProceduralMotion motion;
};

// What a procedural corpus is made of. The defaults make the sentences and motions of the
// corpora made before each option existed, but for `actions` (whole-body makes those).
struct SynthOptions {
  Variation variation = Variation::kVaried;  // what no sentence states (procedural.hpp)
  Phrasing phrasing = Phrasing::kProcedural;
  MeaningSet meanings = MeaningSet::kClassic;
  double two_clause_share = kTwoClauseShare;  // in [0, 1] (kClassic meanings)
  // A corpus for a model that must know everything (the shipped one): the held-out
  // combinations go to train/val/test like any sample, and there is no test_compositional.
  bool all_combinations = false;
  // kWholeBody: the corpora made before the arm, trunk and head actions (see ActionSet).
  ActionSet actions = ActionSet::kAll;
};

// The same (seed, index) gives the same meaning, sentence and subject in either variation, and
// the same meaning, subject and motion in either phrasing (a kit sentence is drawn from a
// stream of its own). Another two_clause_share gives other samples.
SynthSample synth_sample(std::uint64_t seed, std::uint64_t index, double fps,
                         const SynthOptions& options = {});

// What the sample's motion does: its full meaning with the counts made and the durations
// measured (clause_duration_s) on each clause's frames, and those frames.
Performance performance_of(const SynthSample& sample);

}  // namespace jl2p
