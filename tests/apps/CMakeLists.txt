# `glissade bench`, run as the built binary on a tiny horizon.
glissade_add_cli_test(NAME test_apps_bench_cli SOURCES test_bench_cli.cpp LIBS nlohmann_json::nlohmann_json)
# `glissade optimize`: a diverged run writes nothing and says why.
glissade_add_cli_test(NAME test_apps_optimize_cli SOURCES test_optimize_cli.cpp)
# The start-up CPU check of the built command, under QEMU's user-mode emulator.
glissade_add_cli_test(NAME test_apps_cpu_check_cli SOURCES test_cpu_check_cli.cpp LIBS glissade_model)
