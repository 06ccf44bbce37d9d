name: leg
urdf: leg.urdf
base: &b base
contacts: [{name: tip, link: *b, radius: 0, offset: [1e-3, -0, .5e1]}]
nominal: {base_position: [0, 0, 1], joints: {}}
effort_limit: 1
velocity_limit: .inf
