# LAFAN1 (Ubisoft La Forge animation dataset) BVH: centimetres, y up, 30 fps.
# Each KIT joint (jl2p/motion/skeleton.hpp) is the origin of the BVH joint named here; "X.end"
# is the End Site of X. Names are compared without a namespace prefix ("ns:Hips" is "Hips").
name: lafan1
description: Ubisoft La Forge LAFAN1, centimetres, y up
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
  LMrot: LeftToe
  LF: LeftToe.end
  RH: RightUpLeg
  RK: RightLeg
  RA: RightFoot
  RMrot: RightToe
  RF: RightToe.end
# No KIT counterpart: the middle spine joint and the clavicles.
dropped: [Spine1, LeftShoulder, RightShoulder]
