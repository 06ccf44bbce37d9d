robot: ../models/anymal/anymal_locked_haa.yaml
horizon: 1e-2
costs: {regularization: {joint_position: [1, 2]}, unknown_term: 1}
