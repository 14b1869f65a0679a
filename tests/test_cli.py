import subprocess
import sys

from bm2cp.cli import COMMANDS, build_parser, main


def test_every_listed_command_is_present_and_documented():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    names = set(sub.choices)
    assert names == {c.replace("_", "-") for c in COMMANDS}
    for name, p in sub.choices.items():
        assert p.description and len(p.description) > 40, name


def test_no_command_prints_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "simulate" in capsys.readouterr().out


def test_bad_input_is_one_line_not_a_traceback(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "bm2cp.cli", "check-dataset", str(tmp_path / "nope")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert "nope" in proc.stderr


def test_overrides_are_accepted_after_flags():
    from bm2cp.cli import parse_args

    args = parse_args(build_parser(), ["eval", "runs/x", "a.b=1", "--split", "test", "model.params.comm.threshold=0.05"])
    assert args.split == "test"
    assert args.overrides == ["a.b=1", "model.params.comm.threshold=0.05"]


def test_unknown_flag_is_still_an_error(capsys):
    import pytest

    with pytest.raises(SystemExit) as exc:
        main(["eval", "runs/x", "--no-such-flag"])
    assert exc.value.code == 2
    assert "--no-such-flag" in capsys.readouterr().err
