# Mixamo characters exported as BVH (joints "mixamorig:Hips", ...): centimetres, y up.
# Each KIT joint (jl2p/motion/skeleton.hpp) is the origin of the BVH joint named here; "X.end"
# is the End Site of X; of a list, the first the file has wins. Names are compared without
# their namespace prefix, so "mixamorig:Hips" and "Hips" both match.
name: mixamo
description: Mixamo rig (mixamorig:*), centimetres, y up
mm_per_unit: 10
joints:
  root: Hips
  BP: Spine
  BT: Spine2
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
  LF: [LeftToe_End, LeftToeBase.end]
  RH: RightUpLeg
  RK: RightLeg
  RA: RightFoot
  RMrot: RightToeBase
  RF: [RightToe_End, RightToeBase.end]
# No KIT counterpart: the middle spine joint, the clavicles, the fingers and the head top.
dropped: [Spine1, LeftShoulder, RightShoulder, HeadTop_End, "LeftHand*", "RightHand*"]
