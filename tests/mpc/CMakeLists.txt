# Receding-horizon MPC (mpc/): the controller and loop (unit, on our own stepper), the `glissade mpc`
# command (unit: runs the built tool), and the push-recovery acceptance checks in MuJoCo.
glissade_add_test(NAME test_mpc SOURCES test_mpc.cpp LIBS glissade_mpc glissade_sim TIMEOUT 300)
glissade_add_cli_test(NAME test_mpc_cli SOURCES test_mpc_cli.cpp LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
glissade_add_test(NAME test_mpc_push_recovery SOURCES test_push_recovery.cpp LIBS glissade_mpc
  LABELS acceptance TIMEOUT 600)
glissade_add_test(NAME test_mpc_time_windows SOURCES test_time_windows.cpp LIBS glissade_mpc
  LABELS acceptance TIMEOUT 600)
glissade_add_test(NAME test_mpc_walking SOURCES test_walking.cpp LIBS glissade_mpc
  LABELS acceptance TIMEOUT 600)
