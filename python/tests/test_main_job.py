"""The main job (scripts/run-main.sh) writes its results to out/ and changes no tracked file;
refreshing docs/ is scripts/refresh-docs.sh's job."""
import os
import subprocess

import glidersim

REPO = glidersim.repo_path()


def tracked_changes():
    r = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO,
                       capture_output=True, text=True, check=True)
    return r.stdout


def test_main_job_writes_out_only():
    before = tracked_changes()
    stamps = {f: os.stat(os.path.join(REPO, "docs", f)).st_mtime_ns
              for f in ("figure4_states.png", "figure5_trajectories.png", "summary.md")}
    r = subprocess.run(["bash", "scripts/run-main.sh"], cwd=REPO, capture_output=True, text=True,
                       timeout=1200)
    assert r.returncode == 0, r.stderr[-3000:]
    assert tracked_changes() == before
    for f, stamp in stamps.items():
        assert os.stat(os.path.join(REPO, "docs", f)).st_mtime_ns == stamp, f
        assert os.path.getsize(os.path.join(REPO, "out", f)) > 0, f
    assert "| max depth (m) |" in r.stdout
