// Amplitude fitting: the other way to fit a fast human motion into a robot's velocity and
// acceleration limits. Time scaling (time_scaling.hpp) keeps the path and slows it down; this
// keeps the timing and makes the motion's swing smaller, so that a jog keeps its cadence and a
// paced walk its pace on a robot slower than the person.
//
// The path Q (rows = frames dt apart, columns = joints: the IK solution under position limits)
// becomes, per joint j and frame k,
//   body joints     P_j(k) = c_j(k) + a(k) (Q_j(k) - c_j(k))            about the centre c
//   travel joints   P_j(k) = P_j(k-1) + a_j(k) (Q_j(k) - Q_j(k-1))    (a moving base's x, y and
//                   yaw: its velocity is scaled, so a slower robot travels less far)
// where c_j is Q_j's mean over the smoothing window (about a second): the swing shrinks about
// where the motion is on average, so a raised arm stays raised while its wave gets smaller and
// a jog's crouch stays while its stride shortens. (About the rest pose instead, a wave's raised
// arm came down with the swing and no longer read as a wave.) The amplitudes are in (0, 1]: one
// a(k) shared by the body joints (the body's swing shrinks as a whole and keeps its shape), one
// per travel joint. Inside the frames asked to keep their timing each is the largest value with
// |P'_j| <= share * v_j and |P''_j| <= share * a_j by central finite differences at the frames
// ((Q(k+1) - Q(k-1)) / 2dt and (Q(k+1) - 2Q(k) + Q(k-1)) / dt^2; the IK trajectory's backward
// differences and the time scaling's spline measure a little differently, hence the share below
// theirs). The amplitude changes smoothly: the frame-wise need is min-filtered and then averaged
// over the same window, which never exceeds the need at any frame, so it also reaches up to two
// windows (about a second) beyond the kept frames and is 1 beyond that. What the change itself
// adds is removed by a few rounds of measuring P and lowering the need where it still exceeds
// the limits; what is left the final IK solve holds within the limits (as a little lag).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p {

struct AmplitudeFitOptions {
  // Of each velocity and acceleration limit, (0, 1]: below time scaling's 0.9, so a time scaling
  // run after the fit finds the fitted frames within its limits and keeps their timing.
  double limit_share = 0.8;
  double window_s = 0.5;  // half-width of the amplitude's smoothing window, > 0
  int rounds = 4;         // measure-and-lower rounds, >= 1
};

struct AmplitudeFit {
  Eigen::MatrixXd path;               // P, the same shape as Q
  Eigen::MatrixXd amplitude;          // a_j(k), the same shape; 1 where the motion is unchanged
  std::vector<double> min_amplitude;  // per joint, the smallest a_j(k)
  int limiting_joint = -1;            // the joint whose need set the smallest amplitude
  bool changed() const;
};

// `keep_timing` has one entry per frame (true: fit this frame's amplitude); `travel` (true: a
// travel joint) one per joint. A body joint's position limits hold (P is between Q and means of
// Q); a travel joint is assumed to have none.
// std::invalid_argument for shapes that disagree, a dt that is not positive and finite, or options
// out of range.
AmplitudeFit fit_amplitude(const Eigen::MatrixXd& path, const std::vector<JointLimits>& limits,
                           const std::vector<bool>& travel, const std::vector<bool>& keep_timing,
                           double dt, const AmplitudeFitOptions& options = {});

}  // namespace jl2p
