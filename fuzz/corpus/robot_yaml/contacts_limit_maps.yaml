name: anymal_knees
urdf: anymal.urdf
base: base
feet:
  - {name: LF, link: LF_FOOT, radius: 0.031, offset: [0, 0, 0.02325]}
contacts:
  - {name: LF_KNEE, link: LF_SHANK, radius: 0.04}
  - {name: BODY, link: base, radius: 0.1, offset: [0, 0, -0.05]}
nominal:
  base_position: [0, 0, 0.5]
  base_orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]
  joints: {LF_HFE: 0.7, LF_KFE: -1.0, LH_HAA: -0.1, LH_HFE: -0.7, LH_KFE: 1.0,
           RF_HAA: 0.1, RF_HFE: 0.7, RF_KFE: -1.0, RH_HAA: 0.1, RH_HFE: -0.7, RH_KFE: 1.0}
effort_limit: {LF_HAA: 80, LF_HFE: 80, LF_KFE: 80, LH_HAA: 80, LH_HFE: 80, LH_KFE: 80,
               RF_HAA: 80, RF_HFE: 80, RF_KFE: 80, RH_HAA: 80, RH_HFE: 80, RH_KFE: 80}
velocity_limit: 15
locked_joints: {LF_HAA: -0.1}
