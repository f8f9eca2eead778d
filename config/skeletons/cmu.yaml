# CMU Graphics Lab Motion Capture Database as BVH (the cgspeed conversions and the files derived
# from them): y up, 120 fps; one unit is 0.056444 m (the CMU FAQ's (1/0.45) * 2.54 cm).
# Each KIT joint (jl2p/motion/skeleton.hpp) is the origin of the BVH joint named here; "X.end"
# is the End Site of X. Names are compared without a namespace prefix.
name: cmu
description: CMU mocap (cgspeed BVH), 0.056444 m per unit, y up
mm_per_unit: 56.444
joints:
  root: Hips
  BP: Spine
  BT: Spine1
  BLN: Neck
  BUN: Head
  LS: LeftArm
  LE: LeftForeArm
  LW: LeftHand
  RS: RightArm
  RE: RightForeArm
  RW: RightHand
  LH: LeftUpLeg
  LK: LeftLeg
  LA: LeftFoot
  LMrot: LeftToeBase
  LF: LeftToeBase.end
  RH: RightUpLeg
  RK: RightLeg
  RA: RightFoot
  RMrot: RightToeBase
  RF: RightToeBase.end
# No KIT counterpart: the hip offsets, the lower back (at the hips), a neck joint, the
# clavicles and the hands.
dropped: [LHipJoint, RHipJoint, LowerBack, Neck1, LeftShoulder, RightShoulder, LeftFingerBase,
          LeftHandIndex1, LThumb, RightFingerBase, RightHandIndex1, RThumb]
