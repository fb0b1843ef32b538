"""A `script:` job's light `snakemake` object: Snakemake's values, without importing Snakemake."""

import json
import subprocess
import sys
import textwrap

from snakemake.iocontainers import (
    InputFiles,
    Log,
    OutputFiles,
    Params,
    ResourceList,
    Snakemake,
    Wildcards,
)

from pipeline import step_job
from pipeline.step_job import StepList, light_job, light_pickle


def _snakemake_object(**params):
    input_ = InputFiles(["a.ply", "b.ply", "c.ply"])
    input_._set_name("mesh", 0)
    input_._set_name("meshes", 1, end=3)
    output = OutputFiles(["runs.npy", "info.json"])
    output._set_name("runs", 0)
    output._set_name("info", 1)
    values = Params(list(params.values()))
    for index, name in enumerate(params):
        values._set_name(name, index)
    wildcards = Wildcards(["sphere", "t"])
    wildcards._set_name("mesh", 0)
    wildcards._set_name("method", 1)
    resources = ResourceList([1, 1, "/tmp", 1009])
    for index, name in enumerate(("_cores", "_nodes", "tmpdir", "mem_mb")):
        resources._set_name(name, index)
    return Snakemake(input_, output, values, wildcards, 2, resources, Log(["job.log"]),
                     {"q": 10}, "estimate_reference", None, "/work/thickness/steps")


def test_the_light_job_holds_snakemakes_values_by_name_and_position():
    original = _snakemake_object(q=10, parameters={"n": 30, "cone": (0.5, 60)}, first_seed=0)
    light = light_job(original)
    for field in ("input", "output", "params", "wildcards", "resources", "log"):
        ours, theirs = getattr(light, field), getattr(original, field)
        assert isinstance(ours, StepList)
        assert list(ours) == list(theirs) and len(ours) == len(theirs)
        assert ours.keys() == list(theirs.keys())
        for name, value in theirs.items():  # a Namedlist iterates its values, not its names
            assert getattr(ours, name) == value
    assert light.input.mesh == "a.ply" and list(light.input.meshes) == ["b.ply", "c.ply"]
    assert light.params.parameters == {"n": 30, "cone": (0.5, 60)}  # a tuple stays a tuple
    assert getattr(light.input, "reference_info", None) is None
    assert light.params.get("q") == 10 and light.params.get("absent", 7) == 7
    assert (light.threads, light.rule, light.config, light.log[0]) == (
        2, "estimate_reference", {"q": 10}, "job.log")
    assert all(type(path) is str for path in light.input + light.output + light.log)


def test_a_param_that_needs_snakemake_to_unpickle_keeps_snakemakes_preamble():
    assert light_pickle(_snakemake_object(q=10)) is not None
    assert light_pickle(_snakemake_object(names=Wildcards(["x"]))) is None


def test_another_snakemake_series_keeps_its_own_preamble(monkeypatch):
    import snakemake
    from snakemake.script import PythonScript

    stock = PythonScript.generate_preamble
    monkeypatch.setattr(snakemake, "__version__", "10.0.0")
    assert step_job.use_light_preamble() is False
    assert PythonScript.generate_preamble is stock


STEP = """
import json
import sys

json.dump({
    "snakemake_modules": sorted(m for m in sys.modules if m.split(".")[0] == "snakemake"),
    "input": snakemake.input.mesh, "meshes": list(snakemake.input.meshes),
    "output": snakemake.output[0], "params": snakemake.params.parameters,
    "method": snakemake.wildcards.method, "threads": snakemake.threads,
    "log": snakemake.log[0], "type": type(snakemake).__module__,
}, open(snakemake.output[0], "w"))
"""

SNAKEFILE = """
from snakemake.iocontainers import ReportHref
from pipeline.step_job import use_light_preamble

use_light_preamble()


rule all:
    input:
        "light/t.json",
        "stock/t.json",


rule light:
    input:
        mesh="a.ply",
        meshes=["b.ply", "c.ply"],
    output:
        "light/{method}.json",
    log:
        "logs/light/{method}.log",
    threads: 1
    params:
        parameters={"n": 30, "cone": [0.5, 60]},
    script:
        "step.py"


use rule light as stock with:
    output:
        "stock/{method}.json",
    log:
        "logs/stock/{method}.log",
    params:
        parameters={"n": 30, "cone": [0.5, 60]},
        snakemake_value=ReportHref("x"),
"""


def test_a_workflow_job_reads_its_values_without_importing_snakemake(tmp_path):
    for name in ("a.ply", "b.ply", "c.ply"):
        (tmp_path / name).write_text("")
    (tmp_path / "step.py").write_text(STEP)
    (tmp_path / "Snakefile").write_text(textwrap.dedent(SNAKEFILE))
    done = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "--quiet"],
                          check=False, cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    light = json.loads((tmp_path / "light" / "t.json").read_text())
    assert light == {
        "snakemake_modules": [], "input": "a.ply", "meshes": ["b.ply", "c.ply"],
        "output": "light/t.json", "params": {"n": 30, "cone": [0.5, 60]}, "method": "t",
        "threads": 1, "log": "logs/light/t.log", "type": "pipeline.step_job"}
    stock = json.loads((tmp_path / "stock" / "t.json").read_text())
    assert stock["type"] == "snakemake.iocontainers" and "snakemake" in stock["snakemake_modules"]
    assert {key: stock[key] for key in ("input", "meshes", "params", "method")} == {
        key: light[key] for key in ("input", "meshes", "params", "method")}
