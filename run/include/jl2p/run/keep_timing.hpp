// Which parts of a planned command keep the person's timing on a robot slower than the person
// (RetargetOptions::keep_timing, used by FitMode::kAuto): the clauses whose pace or length is
// what was asked. A jog or a run is told from a walk by its pace; a walk with a stated pace
// ("slowly", "at a fast pace") and any clause held for a stated time ("wave for six seconds")
// have their pace or length asked for. Slowed down to the robot's limits they would become
// something else, so the robot makes their swing smaller instead. Every other clause (a plain or
// counted walk, counted waves, a turn, a jump, a bow) is slowed down along its path and keeps
// its size, so that its steps, jumps and waves stay large enough to count. The rule was chosen
// on corpora of seed 5, never on the seed-4 corpora the figures are measured on
// (bench/RESULTS.md, "Keep the rhythm": counted waves kept this way stopped reading as waves).
#pragma once

#include <vector>

#include "jl2p/data/meaning.hpp"
#include "jl2p/model/motion_plan.hpp"
#include "jl2p/retarget/retarget.hpp"

namespace jl2p::run {

// `planned`: the clause as planned, `stated`: what the sentence said of it.
bool keeps_timing(const Clause& planned, const Clause& stated);

// The spans of the plan's clauses that keep their timing, seconds from the motion's first frame,
// scaled from the plan's duration to the motion's `motion_seconds` (its frames / fps: a motion
// made longer or shorter than planned).
std::vector<TimeSpan> keep_timing_spans(const model::MotionPlan& plan, double motion_seconds);

}  // namespace jl2p::run
