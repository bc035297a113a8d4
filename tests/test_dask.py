"""The evaluator on a real Dask cluster (on 127.0.0.1) gives the local backend's results."""
import numpy as np
import pytest

from wallfollow import cli
from wallfollow.evaluation import BlockedKFold, evaluate

distributed = pytest.importorskip("dask.distributed")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as local:
        yield local


def test_dask_backend_equals_the_local_backend(cluster):
    local = evaluate(["DT", "GNB", "RFC"], (4, 2), n_iterations=4, cache=False, n_jobs=2)
    with distributed.Client(cluster):
        remote = evaluate(["DT", "GNB", "RFC"], (4, 2), n_iterations=4, cache=False, n_jobs=-1,
                          backend="dask")
        blocked = evaluate("RFC", 2, cv=BlockedKFold(3), cache=False, n_jobs=-1, backend="dask")
    assert np.array_equal(local.accuracy, remote.accuracy)
    assert blocked.accuracy.equals(evaluate("RFC", 2, cv=BlockedKFold(3), cache=False).accuracy)


def test_command_line_runs_on_the_cluster(cluster, tmp_path, capsys):
    output = tmp_path / "results.csv"
    status = cli.main(["evaluate", "--models", "DT", "--sensors", "2", "--iterations", "3",
                       "--backend", "dask", "--scheduler", cluster.scheduler_address,
                       "--output", str(output), "--cache-dir", str(tmp_path / "cache")])
    assert status == 0
    assert output.read_text().count("\n") == 4  # header and three splits


def test_dask_backend_without_a_scheduler_is_refused(capsys):
    with pytest.raises(SystemExit) as exit_info:
        cli.main(["evaluate", "--models", "DT", "--backend", "dask"])
    assert exit_info.value.code == 2
    assert "--backend dask needs --scheduler ADDRESS" in capsys.readouterr().err
