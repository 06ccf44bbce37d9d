"""The emerging gait (paper III-B2): no contact schedule, a gait appears. Writes emerging_gait.html."""
import pathlib, sys
import glissade

scenario = glissade.load_scenario(str(pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "emerging_gait.yaml"))
outcome = glissade.optimize_scenario(scenario, max_iterations=int(sys.argv[1]) if len(sys.argv) > 1 else -1,
                                     callback=lambda it: print(f"iteration {it['iteration']:3d}  cost {it['cost']:.6g}"))
m = outcome.metrics
print(f"{outcome.status.description}: base {m.base_displacement[0]:.3f} m forward, {sum(m.lift_off_count)} lift-offs")
print("report:", outcome.report("emerging_gait.html"))
