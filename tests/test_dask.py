"""Simulations on a real Dask LocalCluster with worker processes: the same best.json."""


import distributed

from emot.gep.algorithm import GepConfig
from emot.run import config as cfg
from emot.run import runner

TINY = cfg.RunConfig(generations=3, duration=0.5, head=5, seed=2,
                     gep=GepConfig(population_size=10))


def test_dask_workers_give_the_local_result(tmp_path):
    local = runner.evolve(TINY, tmp_path / "local")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = runner.evolve(TINY, tmp_path / "dask", executor=client.get_executor(),
                               workers=len(client.nthreads()))
    assert remote.best == local.best


def test_cli_dask_address(tmp_path):
    import json
    import subprocess
    import sys

    args = ["evolve", "jumper", "--population", "8", "--generations", "2", "--duration", "0.3",
            "--quiet", "--no-video", "--no-glb", "--no-report", "--seed", "3"]
    local = subprocess.run([sys.executable, "-m", "emot.cli", *args, "--out",
                            str(tmp_path / "local")], capture_output=True, text=True)
    assert local.returncode == 0, local.stderr
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        remote = subprocess.run([sys.executable, "-m", "emot.cli", *args, "--out",
                                 str(tmp_path / "dask"), "--dask", cluster.scheduler_address],
                                capture_output=True, text=True)
    assert remote.returncode == 0, remote.stderr
    workers = subprocess.run([sys.executable, "-m", "emot.cli", *args, "--out",
                              str(tmp_path / "workers"), "--workers", "2"],
                             capture_output=True, text=True)
    assert workers.returncode == 0, workers.stderr
    a, b, c = (json.loads((tmp_path / x / "best.json").read_text())
               for x in ("local", "dask", "workers"))
    assert a == b == c
