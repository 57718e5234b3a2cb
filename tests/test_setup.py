"""Set-up is idempotent, and a failing step says which one and why in one line."""
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import setup_workspace as sw  # noqa: E402


@pytest.mark.ros
def test_second_setup_run_is_a_no_op():
    first = subprocess.run([sys.executable, str(ROOT / "tools" / "setup_workspace.py")],
                           capture_output=True, text=True, timeout=900)
    assert first.returncode == 0, first.stderr
    stamp_before = (ROOT / ".venv" / ".etcc-setup.json").read_text()
    marker = ROOT / "install" / "setup.bash"
    mtime = marker.stat().st_mtime_ns
    second = subprocess.run([sys.executable, str(ROOT / "tools" / "setup_workspace.py")],
                            capture_output=True, text=True, timeout=120)
    assert second.returncode == 0, second.stderr
    assert "done in" not in second.stdout, f"a step ran again:\n{second.stdout}"
    assert "workspace ready" in second.stdout
    assert (ROOT / ".venv" / ".etcc-setup.json").read_text() == stamp_before
    assert marker.stat().st_mtime_ns == mtime


def test_a_failing_step_reports_its_name_and_reason(tmp_path, monkeypatch):
    monkeypatch.setattr(sw, "LOGDIR", tmp_path)
    with pytest.raises(sw.StepFailed) as e:
        sw._run("pip", [sys.executable, "-c", "import sys; print('noise'); "
                        "print('ERROR: No matching distribution found for nothing==0'); "
                        "sys.exit(1)"])
    assert e.value.step == "pip"
    assert "No matching distribution found for nothing==0" in e.value.why
    assert "\n" not in e.value.why
    assert (tmp_path / "pip.log").exists()


def test_setup_main_prints_one_line_on_failure(monkeypatch, capsys):
    def boom():
        raise sw.StepFailed("colcon", "CMake could not find rosidl_typesupport_c")
    monkeypatch.setattr(sw, "STEPS", [("colcon", boom)])
    assert sw.main() == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["etcc setup: step 'colcon' failed: CMake could not find rosidl_typesupport_c"]
