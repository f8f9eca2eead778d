// The procedural motion-language corpus: random meanings (what KIT-ML's texts talk about
// most), a sentence in KIT-ML's style for each with many paraphrases, and a motion animated
// from it on a random subject.
//
// Every sample is a pure function of (seed, index), so samples can be made in parallel and
// any one of them remade alone.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "jl2p/data/meaning.hpp"
#include "jl2p/data/procedural.hpp"

namespace jl2p {

// A meaning with every attribute the animation needs chosen (direction, speed, count, side,
// angle, rotation), one clause or (15%) two.
Meaning sample_full_meaning(std::mt19937_64& rng);

struct Description {
  std::string sentence;
  Meaning stated;  // the attributes the sentence states; the rest are kNone / 0
};

// A sentence for `full`; it may leave attributes unsaid (never the action, never a side).
Description describe_meaning(const Meaning& full, std::mt19937_64& rng);

struct SynthSample {
  std::string id;        // "s000042"
  Meaning full;          // what the motion does
  Description text;      // what the sentence says (the sample's labels)
  double height_mm = 0;  // the subject
  ProceduralMotion motion;
};

// The same (seed, index) gives the same meaning, sentence and subject in either variation.
SynthSample synth_sample(std::uint64_t seed, std::uint64_t index, double fps, Variation variation = Variation::kVaried);

// Meaning combinations held out of training for the compositional test split: jogging
// backward, hopping on the right leg, kicking with the left foot. True if any clause of
// `meaning` is one of them; the corpus applies it to the full meaning, so that neither the text
// nor the motion of a training sample shows a held-out combination.
bool is_held_out_combination(const Meaning& stated);

}  // namespace jl2p
