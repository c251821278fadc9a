"""Every bad `drft run` / `drft map` config of the bad-input corpus (tests/data/bad_configs) raises
drft.ConfigError (a ValueError) from Python with the CLI's message: the same text as the CLI's
"error: ..." line, naming the JSON path. Nothing crashes the interpreter."""

import json
import math

import pytest

import drft
from conftest import SOURCE_DIR, run_cli

CORPUS = SOURCE_DIR / "tests/data/bad_configs"


def python_case(case):
    """(function, kwargs) of a corpus case, or None when it has no Python form (a --set without '=',
    a --resume onto a prepared checkpoint, a value Python's JSON reads as infinity)."""
    fn = {"run": drft.run, "map": drft.map}.get(case["command"])
    if fn is None:
        return None
    kwargs, sets, args = {}, {}, list(case.get("args", []))
    while args:
        a = args.pop(0)
        if a == "--force":
            kwargs["force"] = True
        elif a == "--set":
            key, eq, text = args.pop(0).partition("=")
            if not eq:
                return None
            try:
                value = json.loads(text)
            except ValueError:
                value = text
            if isinstance(value, float) and not math.isfinite(value):
                return None
            sets[key] = value
        else:
            return None
    kwargs["set"] = sets
    return fn, kwargs


CASES = [c for c in json.loads((CORPUS / "cases.json").read_text())["cases"] if python_case(c)]


def test_the_corpus_has_cases():
    assert len(CASES) > 60


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_bad_config_raises_config_error_like_the_cli(case, tmp_path, monkeypatch):
    monkeypatch.chdir(CORPUS)
    fn, kwargs = python_case(case)
    with pytest.raises(drft.ConfigError) as info:
        fn(case["config"], **kwargs)
    message = str(info.value)
    for expected in case["expect"]:
        assert expected in message
    assert isinstance(info.value, ValueError)
    assert info.value.path in message  # the JSON path (empty: the top level) or the file
    cli = run_cli(case["command"], case["config"], "-o", tmp_path / "out", "-q", *case.get("args", []), cwd=CORPUS,
                  check=False)
    assert cli.returncode == 2
    assert cli.stderr.startswith("error: " + message)


def test_path_attribute_names_the_key(src, monkeypatch):
    monkeypatch.chdir(src)
    with pytest.raises(drft.ConfigError) as info:
        drft.run("data/configs/paper_example.json", **{"launch.angle_deg": 95})
    assert info.value.path == "launch.angle_deg"
    assert str(info.value) == "launch.angle_deg = 95: must be in (0, 90] [deg]"


def test_other_bad_inputs(src, monkeypatch):
    monkeypatch.chdir(src)
    with pytest.raises(TypeError):
        drft.run(42)
    with pytest.raises(drft.ConfigError):
        drft.run("no/such/config.json")
    with pytest.raises(drft.ConfigError):
        drft.gravity("jupiterr")
    with pytest.raises(drft.ConfigError):
        drft.Medium.load("no/such/medium.json")
    with pytest.raises(drft.ConfigError):
        drft.run({"gravity": "earth"})
