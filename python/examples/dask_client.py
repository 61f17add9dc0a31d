"""The Dask client the examples share: a running scheduler (--scheduler ADDRESS), or a LocalCluster
of worker processes (--workers N), one thread each (the library releases the GIL, but a process a
worker keeps the numbers independent of how Python threads are scheduled)."""
import contextlib


def add_cluster_options(ap):
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: start a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")


@contextlib.contextmanager
def dask_client(args):
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        with Client(args.scheduler) as client:
            yield client
    else:
        with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            yield client
