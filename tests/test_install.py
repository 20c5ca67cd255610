"""An installed theo (`cmake --install BUILD --prefix PREFIX`) finds its plot scripts in
PREFIX/share/theo/plot, relative to its executable, without THEO_SOURCE_DIR and from any working
directory; it draws the same numbers as the build-tree theo; with its scripts missing it fails
naming the installed path (it never falls back to a source tree); THEO_SOURCE_DIR still takes
precedence. Run by ctest under /usr/bin/python3 with THEO_BINARY, THEO_SOURCE_DIR, THEO_BUILD_DIR."""
import os
import shutil
import subprocess
import tempfile

from theo_cli import check_png, rows

THEO = os.environ["THEO_BINARY"]
SOURCE = os.environ["THEO_SOURCE_DIR"]
BUILD = os.environ["THEO_BUILD_DIR"]
STUDY = os.path.join(SOURCE, "studies", "validation", "validation.toml")


def run(binary, arguments, env, cwd, expect=0):
    r = subprocess.run([binary] + arguments, capture_output=True, text=True, env=env, cwd=cwd)
    assert r.returncode == expect, (binary, arguments, r.returncode, r.stdout, r.stderr)
    return r


tmp = tempfile.mkdtemp(prefix="theo_install_")
try:
    prefix = os.path.join(tmp, "prefix")
    subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix], check=True, capture_output=True)
    installed = os.path.join(prefix, "bin", "theo")
    scripts = os.path.join(prefix, "share", "theo", "plot")
    assert os.access(installed, os.X_OK), os.listdir(prefix)
    expected = sorted(n for n in os.listdir(os.path.join(SOURCE, "tools", "plot")) if n.endswith(".py"))
    assert sorted(os.listdir(scripts)) == expected, (os.listdir(scripts), expected)

    env = {k: v for k, v in os.environ.items() if k != "THEO_SOURCE_DIR"}
    work = os.path.join(tmp, "work")  # neither the source tree nor the build tree
    os.makedirs(work)
    flight = os.path.join(work, "f.h5")
    run(installed, ["fly", STUDY, "-o", flight], env, work)
    run(installed, ["plot", flight, "-o", "f.png", "--csv", "installed.csv"], env, work)
    check_png(os.path.join(work, "f.png"))
    run(THEO, ["plot", flight, "--csv", os.path.join(work, "build_tree.csv")], env, work)
    assert rows(os.path.join(work, "installed.csv")) == rows(os.path.join(work, "build_tree.csv"))

    # Its own scripts or none: a missing installed script is an installation problem (exit 1).
    os.rename(os.path.join(scripts, "plot_flight.py"), os.path.join(scripts, "moved.py"))
    r = run(installed, ["plot", flight, "-o", "g.png"], env, work, expect=1)
    assert f"plot script {os.path.join(scripts, 'plot_flight.py')} not found" in r.stderr, r.stderr
    assert "cmake --install" in r.stderr, r.stderr
    assert not os.path.exists(os.path.join(work, "g.png"))
    # THEO_SOURCE_DIR names a source tree explicitly and wins.
    run(installed, ["plot", flight, "-o", "g.png"], dict(env, THEO_SOURCE_DIR=SOURCE), work)
    check_png(os.path.join(work, "g.png"))
    print("ok")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
