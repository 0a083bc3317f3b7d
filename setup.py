"""ament_python build of dmp_kick: console scripts go to lib/dmp_kick (see setup.cfg)."""

from pathlib import Path

from setuptools import find_packages, setup

PACKAGE = "dmp_kick"
HERE = Path(__file__).parent


def tree(folder: str) -> list[tuple[str, list[str]]]:
    """(share/dmp_kick/<dir>, [files]) for every directory below ``folder``."""
    entries = []
    for directory in sorted(p for p in [HERE / folder, *(HERE / folder).rglob("*")] if p.is_dir()):
        files = sorted(str(f.relative_to(HERE)) for f in directory.iterdir() if f.is_file())
        if files:
            entries.append((f"share/{PACKAGE}/{directory.relative_to(HERE)}", files))
    return entries


NODES = {
    "learner": "dmp_kick.nodes.learner:main",
    "planner": "dmp_kick.nodes.planner:main",
    "ik": "dmp_kick.nodes.ik:main",
    "sim_bridge": "dmp_kick.nodes.sim_bridge:main",
    "lola_bridge": "dmp_kick.nodes.lola_bridge:main",
    "sim": "dmp_kick.nodes.sim:main",
    "player": "dmp_kick.nodes.player:main",
    "recorder": "dmp_kick.nodes.recorder:main",
    "viz": "dmp_kick.nodes.viz:main",
}

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test", "test.*"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        *tree("config"),
        *tree("msg_docs"),
        *tree("models"),
        *tree("data"),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="dmp_kick developers",
    maintainer_email="dev@dmp-kick.invalid",
    description="NAO kick from one demonstration: DMP foot, ZMP pelvis, pinocchio IK, MuJoCo.",
    license="BSD-3-Clause",
    tests_require=["pytest"],
    entry_points={
        "console_scripts": [
            *(f"{name} = {target}" for name, target in NODES.items()),
            "dmp-kick = dmp_kick.cli:main",
        ],
    },
)
