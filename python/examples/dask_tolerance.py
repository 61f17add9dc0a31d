"""A tolerance study's Monte Carlo spread over Dask workers, equal to one local run (docs/tolerance.md).

Sample i of a study depends on its seed and i alone, so shards measured on any workers, in any
order, are the parts one run measures. The study here: the thesis's A.2 P2P2 joint made with 0.005
of play per side, its 20 dimensions uniform in their bands (pins 0.002 in x and y, 0.001 in radius;
working faces 0.002 in offset, 0.05 deg in angle).

    python3 dask_tolerance.py OUT.json                        # 100,000 parts on a LocalCluster of 2 processes
    python3 dask_tolerance.py OUT.json --samples 2000 --check # fewer, and the local run compared
    python3 dask_tolerance.py OUT.json --scheduler tcp://HOST:8786   # an existing cluster

OUT.json gets the parts that bind and escape and the rotation's percentiles (numpy's linear rule,
the one tolerance.json uses, so they agree to the last bit; the mean to 1e-12, summed in another
order).
"""
import argparse
import json

import numpy as np

import vjsynth

REQUEST = {"bands": {"position": 0.002, "radius": 0.001, "offset": 0.002, "angle_deg": 0.05}, "seed": 1}


def geometry():
    return vjsynth.Geometry.from_family("P2P2", theta_deg=76, radius=0.1, clearance=0.005)


def shard(first, count):
    """One shard of parts: runs on a worker, returns plain rows."""
    return vjsynth.tolerance_samples(geometry(), REQUEST, first, count, threads=1)


def summary(rows):
    """What tolerance.json's monte_carlo says, from the rows."""
    ok = np.array([r["max_undesired_rotation_deg"] for r in rows if not r["blocked"] and not r["escapes"]])
    out = {"samples": len(rows),
           "blocked_fraction": sum(r["blocked"] for r in rows) / len(rows),
           "escape_fraction": sum((not r["blocked"]) and r["escapes"] for r in rows) / len(rows)}
    if ok.size:
        out["max_undesired_rotation_deg"] = {"mean": float(ok.mean()), "max": float(ok.max()),
                                             **{f"p{q}": float(np.percentile(ok, q)) for q in (50, 90, 95, 99)}}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", help="JSON file to write")
    ap.add_argument("--samples", type=int, default=100000)
    ap.add_argument("--shard", type=int, default=1000, help="parts per task (default 1000)")
    ap.add_argument("--check", action="store_true", help="also run the study locally and compare")
    from dask_client import add_cluster_options, dask_client  # beside this file

    add_cluster_options(ap)
    args = ap.parse_args()
    starts = range(0, args.samples, args.shard)

    def run(client):
        futures = [client.submit(shard, s, min(args.shard, args.samples - s), pure=True) for s in starts]
        return [row for part in client.gather(futures) for row in part]

    with dask_client(args) as client:
        rows = run(client)
    result = summary(rows)
    print(f"{len(rows)} parts on Dask in {len(starts)} shards: {json.dumps(result)}")
    if args.check:
        local = vjsynth.analyse(geometry(), "tolerance", {**REQUEST, "samples": args.samples, "worst_case_evaluations": 0})
        mc = local["monte_carlo"]
        # The same parts, so the same fractions and order statistics to the last bit; the mean to
        # 1e-12 (numpy sums pairwise, the study in order).
        got, want = result["max_undesired_rotation_deg"], mc["max_undesired_rotation_deg"]
        same = all(mc[k] == result[k] for k in ("samples", "blocked_fraction", "escape_fraction")) and \
            all(want[k] == got[k] for k in ("p50", "p90", "p95", "p99", "max")) and \
            abs(want["mean"] - got["mean"]) <= 1e-12 * abs(want["mean"])
        result["local_run_equal"] = same
        print("the local run gives the same numbers" if same else "the local run DIFFERS: " + json.dumps(mc))
    with open(args.out, "w") as f:
        json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
