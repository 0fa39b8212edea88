"""``okami-generate``: bad input stops before any work with one line naming the flag, exit status 2."""

from __future__ import annotations

import json

import pytest

from datagen import cli


def main(argv: list[str]) -> int:
    """The CLI's exit status, whether argparse or the CLI itself refused."""
    try:
        return cli.main(argv)
    except SystemExit as e:
        return int(e.code or 0)


@pytest.mark.parametrize(
    ("argv", "match"),
    [
        (["--task", "pour"], "unknown task 'pour'"),
        (["--task", "drawer", "--episodes", "0"], "--episodes"),
        (["--task", "drawer", "--format", "lerobot,zarr"], "--format"),
        (["--task", "drawer", "--image-size", "2000"], "--image-size must be at most 1024"),
        (["--task", "drawer", "--distractors", "9"], "--distractors must be at most 8"),
        (["--task", "drawer", "--keep", "failures"], "--keep"),
        (["--task", "drawer", "--seed", "-1"], "--seed"),
        (["--task", "drawer", "--collision-hull-vertices", "3"], "--collision-hull-vertices: must be an integer >= 4"),
        (["--task", "drawer", "--localisation", "segmentation"], "--localisation"),
        (["--task", "drawer", "--localisation", "oracle-masks", "--no-vision"], "not allowed with"),
    ],
)
def test_bad_arguments_exit_2_naming_the_flag(argv, match, tmp_path, capsys):
    assert main([*argv, "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert match in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists(), "nothing written"


def test_a_non_empty_out_is_refused_before_planning(tmp_path, capsys):
    (tmp_path / "mine.txt").write_text("x")
    assert main(["--task", "drawer", "--out", str(tmp_path)]) == 2
    assert "--resume" in capsys.readouterr().err


def test_resume_with_other_settings_is_refused(tmp_path, capsys):
    okami = tmp_path / "okami"
    okami.mkdir()
    settings = {"task": "drawer", "seed": 0, "formats": ["lerobot"], "image_size": 224, "depth": False}
    settings |= {"keep": "successes", "method": "okami", "localisation": "vision", "distractors": 0}
    (okami / "config.json").write_text(json.dumps({"data_settings": settings, "plan_hash": "x"}))
    assert main(["--task", "drawer", "--out", str(tmp_path), "--resume", "--method", "orion"]) == 2
    assert "generated with --method 'okami', not 'orion'" in capsys.readouterr().err


def test_a_run_from_before_the_named_modes_resumes_only_as_oracle_masks(tmp_path, capsys):
    """Its ``"vision": true`` read the renderer's segmentation: resuming it as today's vision is refused."""
    okami = tmp_path / "okami"
    okami.mkdir()
    settings = {"task": "drawer", "seed": 0, "formats": ["lerobot"], "image_size": 224, "depth": False}
    settings |= {"keep": "successes", "method": "okami", "vision": True, "distractors": 0}
    (okami / "config.json").write_text(json.dumps({"data_settings": settings, "plan_hash": "x"}))
    assert main(["--task", "drawer", "--out", str(tmp_path), "--resume"]) == 2
    assert "generated with --localisation 'oracle-masks', not 'vision'" in capsys.readouterr().err


def test_an_unwritable_out_is_refused(tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    assert main(["--task", "drawer", "--out", str(tmp_path / "file" / "out")]) == 2
    assert "--out" in capsys.readouterr().err


def test_resume_keeps_the_runs_collision_hulls(tmp_path, capsys):
    """A run resumes only with its own hulls; a run from before the option had the hulls as shipped."""
    okami = tmp_path / "okami"
    okami.mkdir()
    settings = {"task": "drawer", "seed": 0, "formats": ["lerobot"], "image_size": 224, "depth": False}
    settings |= {"keep": "successes", "method": "okami", "localisation": "vision", "distractors": 0}
    (okami / "config.json").write_text(json.dumps({"data_settings": {**settings, "collision_hull_vertices": 32}}))
    assert main(["--task", "drawer", "--out", str(tmp_path), "--resume"]) == 2
    assert "generated with --collision-hull-vertices 32, not None" in capsys.readouterr().err

    from datagen.config import GenerateConfig
    from datagen.generate import ResumeMismatch, check_out

    (okami / "config.json").write_text(json.dumps({"data_settings": settings}))
    assert check_out(GenerateConfig(task="drawer", out=tmp_path), resume=True)
    with pytest.raises(ResumeMismatch, match="--collision-hull-vertices None, not 64"):
        check_out(GenerateConfig(task="drawer", out=tmp_path, collision_hull_vertices=64), resume=True)


def test_multi_ccd_reaches_the_env_and_a_run_from_before_it_resumes_with_it_on(tmp_path):
    """``--no-multi-ccd`` turns it off in the env the workers build; a run whose settings predate the option
    had it on, so it resumes as it is and refuses to resume with it off."""
    from datagen.cli import build_parser
    from datagen.config import GenerateConfig
    from datagen.generate import ResumeMismatch, check_out

    args = build_parser().parse_args(["--task", "drawer", "--no-multi-ccd", "--out", str(tmp_path)])
    assert args.multi_ccd is False and not hasattr(build_parser().parse_args(["--task", "drawer"]), "multi_ccd")
    assert GenerateConfig(task="drawer", out=tmp_path, multi_ccd=False).env_kwargs()["multi_ccd"] is False
    with pytest.raises(ValueError, match="--multi-ccd must be True or False"):
        GenerateConfig(task="drawer", out=tmp_path, multi_ccd=0)  # type: ignore[arg-type]
    okami = tmp_path / "okami"
    okami.mkdir()
    settings = {"task": "drawer", "seed": 0, "formats": ["lerobot"], "image_size": 224, "depth": False}
    settings |= {"keep": "successes", "method": "okami", "localisation": "vision", "distractors": 0}
    (okami / "config.json").write_text(json.dumps({"data_settings": {**settings, "collision_hull_vertices": None}}))
    assert check_out(GenerateConfig(task="drawer", out=tmp_path), resume=True)
    with pytest.raises(ResumeMismatch, match="--multi-ccd True, not False"):
        check_out(GenerateConfig(task="drawer", out=tmp_path, multi_ccd=False), resume=True)
