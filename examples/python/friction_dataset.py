"""A 4 x 4 grid (friction coefficient x goal distance) of the emerging-gait task run as a batch
on Dask into one Zarr dataset, and a figure made from the dataset alone: the COM-COP deviation
(Fig. 7) and the distance reached, over mu, one line per goal distance.

Rerunning skips the runs already in the dataset; --scheduler runs them on a cluster.

    python3 friction_dataset.py [--dataset friction.zarr] [--out friction_dataset.png]
                                [--iterations K] [--horizon S] [--scheduler ADDRESS]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import glissade.batch  # noqa: E402

SCENARIO = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "emerging_gait.yaml"
MUS = [0.3, 0.5, 0.7, 1.0]
GOALS = [0.2, 0.3, 0.4, 0.5]  # [m] forward


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", default="friction.zarr")
    parser.add_argument("--out", default="friction_dataset.png")
    parser.add_argument("--iterations", type=int, default=-1, help="solver iteration limit (default: the scenario's)")
    parser.add_argument("--horizon", type=float, default=2.0, help="[s]")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (default: a local cluster)")
    args = parser.parse_args()

    runs = glissade.batch.grid(SCENARIO, {"mu": MUS, "costs.goal.base_displacement": [[d, 0, 0] for d in GOALS]},
                               max_iterations=args.iterations, fixed={"horizon": args.horizon})
    result = glissade.batch.run_batch(runs, args.dataset, scheduler=args.scheduler)
    print(f"{len(result.stored)} runs stored, {len(result.skipped)} already in {args.dataset}")

    table = glissade.batch.open_dataset(args.dataset).table().loc[result.keys]  # this grid's runs
    table["goal"] = [g[0] for g in table["costs.goal.base_displacement"]]
    figure, (deviation, reached) = plt.subplots(1, 2, figsize=(9, 3.5))
    for goal, rows in table.groupby("goal"):
        rows = rows.sort_values("mu")
        deviation.plot(rows["mu"], rows["com_cop_deviation"], marker="o", label=f"goal {goal:.1f} m")
        reached.plot(rows["mu"], rows["dx"], marker="o", label=f"goal {goal:.1f} m")
        for _, row in rows.iterrows():
            print(f"goal {goal:.1f} m  mu {row['mu']:.1f}  {row['status']:6s}  dx {row['dx']:.3f} m  "
                  f"COM-COP {row['com_cop_deviation']:.4f} m s  lift-offs {row['lift_offs']}")
    deviation.set(xlabel="friction coefficient", ylabel="COM-COP deviation [m s]")
    reached.set(xlabel="friction coefficient", ylabel="base displacement reached [m]")
    reached.legend()
    figure.tight_layout()
    figure.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
