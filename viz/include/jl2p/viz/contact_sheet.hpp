// A contact sheet: key frames of a motion side by side, for READMEs and issue reports (PNG, SVG
// or PDF by the extension of `out`).
//
// Each key frame is an orthographic view of the KIT skeleton: from the side (the
// performer's right at frame 0: forward (+z) to the right, up (+y) up, the floor (y = 0) as a
// line); from the front (facing the performer: their left (+x) to the right, up up; a wave in
// the frontal plane shows here) or from the top (forward up, so their left is on the left); by
// default (auto) from the side or the front, whichever the motion moves across more. The
// view is centred on the frame's root, so a walk stays in its cell; all cells share one scale. The
// right side of the body is drawn red, the left blue, the spine dark grey, the nearer on top;
// the head is a circle with a nose where the face looks (a nod, a look left read).
// Under each cell: the frame's time in seconds, its number, and its label when the motion has
// labels. At most 8 cells per row; more key frames wrap onto further rows.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::viz {

enum class SheetView { kAuto, kSide, kFront, kTop };

// "auto", "side", "front" or "top"; InputError naming `where` for anything else.
SheetView parse_sheet_view(const std::string& text, const std::string& where);

// What kAuto draws: the front when the joints move across the body (along x, relative to the
// root, from frame 0) more than along it (z): a point to the side, a wave, a clap, a stretch
// out; else the side: a walk, a bow, a kick, a reach forward. InputError (Motion::validate).
SheetView revealing_view(const Motion& motion);

struct ContactSheetOptions {
  int key_frames = 8;  // 1..64; fewer when the motion has fewer frames
  std::string title;   // drawn above the cells when not empty
  SheetView view = SheetView::kAuto;
};

// `count` frame indices spread evenly over 0..frame_count-1, the first and last included,
// strictly increasing (min(count, frame_count) of them).
std::vector<int> key_frame_indices(int frame_count, int count);

// InputError naming `out` for an unknown extension or a key frame count outside 1..64, naming
// `source` for an invalid motion; InputError if `out` exists and `overwrite` is kRefuse.
void write_contact_sheet(const std::filesystem::path& out, const Motion& motion,
                         const std::string& source, const ContactSheetOptions& options,
                         Overwrite overwrite);

}  // namespace jl2p::viz
