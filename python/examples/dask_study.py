"""A parameter study distributed with Dask: the same code on a laptop's LocalCluster or a real cluster.

Each task builds a joint from plain parameters (family, angle, radius, channels) and evaluates it
exactly; the GIL is released while it computes, so threads and processes both scale. Geometry
and Spec objects pickle (as their JSON), so they may be sent to workers too.

    python3 dask_study.py OUT.csv                          # a LocalCluster of 2 worker processes
    python3 dask_study.py OUT.csv --scheduler tcp://HOST:8786   # an existing cluster (dask-scheduler,
                                                           # dask-jobqueue's SLURMCluster, ...)

For Slurm array jobs or GNU parallel without Dask, the CLI splits the same kind of study into
shards and merges them (python/README.md, "On a cluster").
"""
import argparse
import csv
import itertools

import vjsynth

# The study: a P2P2 joint over angle and contact radius, in the thesis's joint units.
THETAS_DEG = [62.0, 66.0, 70.0, 74.0, 78.0]
RADII = [0.04, 0.08, 0.12, 0.16]
FIELDS = ["theta_deg", "radius", "slice_deg", "reachable_deg", "reachable_upper_deg", "escapes"]


def study_point(theta_deg, radius):
    """One design evaluated: runs on a worker, returns plain data."""
    g = vjsynth.Geometry.from_family("P2P2", theta_deg=theta_deg, radius=radius)
    ev = vjsynth.evaluate(g)
    return {"theta_deg": theta_deg, "radius": radius, "slice_deg": ev.max_undesired_rotation_deg,
            "reachable_deg": ev.reachable.rotation_deg, "reachable_upper_deg": ev.reachable.rotation_upper_deg,
            "escapes": ev.reachable.escapes}


def points():
    return list(itertools.product(THETAS_DEG, RADII))


def run(client):
    futures = [client.submit(study_point, t, r, pure=True) for t, r in points()]
    return client.gather(futures)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", help="CSV file to write")
    from dask_client import add_cluster_options, dask_client  # beside this file

    add_cluster_options(ap)
    args = ap.parse_args()
    with dask_client(args) as client:
        rows = run(client)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for row in rows:
            w.writerow({k: repr(v) if isinstance(v, float) else v for k, v in row.items()})
    print(f"{len(rows)} points on Dask; wrote {args.out}")


if __name__ == "__main__":
    main()
