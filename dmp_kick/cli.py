"""The ``dmp-kick`` command line: one entry point, one subcommand per job."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from dmp_kick.core.plan import KickPlan


class CommandError(Exception):
    """A user-facing failure: printed as one line, exit status 2."""


def _export_model(args: argparse.Namespace) -> int:
    from dmp_kick.model import export_models

    for path in export_models(Path(args.directory)):
        print(path)
    return 0


def _make_demo(args: argparse.Namespace) -> int:
    from dmp_kick.bag.demonstration import write_demonstration_bag
    from dmp_kick.bag.io import BagError
    from dmp_kick.core.demonstration import STYLES, make_demonstration

    styles = args.style or list(STYLES)
    for style in styles:
        try:
            demo = make_demonstration(style, args.rate)
        except ValueError as error:
            raise CommandError(str(error)) from error
        path = Path(args.out) / style
        try:
            write_demonstration_bag(path, demo)
        except BagError as error:
            raise CommandError(str(error)) from error
        print(f"{path}: {len(demo.times)} samples at {args.rate:g} Hz, {demo.times[-1]:.2f} s")
    return 0


def _learn(args: argparse.Namespace) -> int:
    from dmp_kick.bag.demonstration import read_demonstration_bag
    from dmp_kick.bag.io import BagError
    from dmp_kick.core.primitive import LearningOptions, learn_primitive
    from dmp_kick.core.primitive_io import save_primitive

    try:
        demos = [read_demonstration_bag(Path(bag)) for bag in args.bags]
        primitive = learn_primitive(demos, LearningOptions(n_bases=args.bases))
    except (BagError, ValueError) as error:
        raise CommandError(str(error)) from error
    save_primitive(primitive, Path(args.out))
    print(
        f"{args.out}: {len(demos)} demonstration(s), contact at {primitive.contact_time:.3f} s, "
        f"kick {primitive.duration:.3f} s"
    )
    return 0


def _recover_bag(args: argparse.Namespace) -> int:
    from dmp_kick.bag.io import BagError
    from dmp_kick.bag.recover import recover_bag

    try:
        recovery = recover_bag(Path(args.source), Path(args.target))
    except BagError as error:
        raise CommandError(str(error)) from error
    print(recovery.describe())
    return 0


def _plan(args: argparse.Namespace) -> int:
    import json

    import numpy as np

    from dmp_kick.core.kick_geometry import BallRefused
    from dmp_kick.core.plan import KickPlanner, PlanOptions
    from dmp_kick.core.primitive_io import load_primitive
    from dmp_kick.kick_data import load_kick_data
    from dmp_kick.resources import default_primitive_file

    try:
        primitive = load_primitive(
            Path(args.primitive) if args.primitive else default_primitive_file()
        )
        data = load_kick_data(
            primitive,
            Path(args.calibration) if args.calibration else None,
            Path(args.workspace) if args.workspace else None,
        )
        for problem in data.problems:
            print(problem, file=sys.stderr)
        options = PlanOptions(method=args.method, kick_foot=args.kick_foot)
        planner = KickPlanner(
            primitive, options, calibration=data.calibration, workspace_map=data.workspace_map
        )
        plan = planner.plan(np.array([args.ball[0], args.ball[1], 0.05]), args.target)
    except (BallRefused, ValueError) as error:
        raise CommandError(str(error)) from error
    summary = plan_summary(plan)
    if args.json:
        summary |= {
            "times": plan.times.tolist(),
            "foot": plan.foot.tolist(),
            "foot_orientation": plan.foot_orientation.tolist(),
            "pelvis": plan.pelvis.tolist(),
            "pelvis_pattern": plan.pelvis_pattern.tolist(),
            "zmp": plan.zmp.tolist(),
            "zmp_correction": plan.zmp_correction.tolist(),
            "zmp_lower": plan.zmp_lower.tolist(),
            "zmp_upper": plan.zmp_upper.tolist(),
            "joint_names": list(plan.joint_names),
            "joint_positions": plan.joint_positions.tolist(),
        }
        print(json.dumps(summary))
    else:
        for key, value in summary.items():
            print(f"{key}: {value}")
    return 0


def plan_summary(plan: KickPlan) -> dict[str, object]:
    """The scalar facts of a plan, for ``dmp-kick plan`` and ``dmp-kick kick``."""
    target = None if plan.target is None else plan.target.tolist()
    return {
        "kick_side": plan.kick_side,
        "method": plan.method,
        "ball": plan.ball.tolist(),
        "target": target,
        "contact_point": plan.contact_point.tolist(),
        "contact_velocity": plan.contact_velocity.tolist(),
        "contact_speed": plan.contact_speed,
        "direction": plan.direction,
        "aim": plan.aim,
        "predicted_rest": plan.predicted_rest.tolist(),
        "speed_limited_by": plan.speed_limited_by,
        "duration": float(plan.times[-1]),
        "samples": len(plan.times),
        "zmp_violation": plan.zmp_violation,
        "planning_time": plan.planning_time,
    }


def _calibrate(args: argparse.Namespace) -> int:
    from dmp_kick.core.distance import CalibrationError, save_calibration
    from dmp_kick.core.primitive_io import load_primitive
    from dmp_kick.progress import progress_bar
    from dmp_kick.resources import default_calibration_file, default_primitive_file
    from dmp_kick.sim.calibration import calibrate, calibration_kick_count

    try:
        primitive = load_primitive(
            Path(args.primitive) if args.primitive else default_primitive_file()
        )
    except ValueError as error:
        raise CommandError(str(error)) from error
    with progress_bar(calibration_kick_count(primitive), "calibrate") as bar:
        try:
            model, runs = calibrate(
                primitive, workers=args.workers, progress=lambda _done, _total: bar.update(1)
            )
        except CalibrationError as error:
            raise CommandError(str(error)) from error
    out = Path(args.out) if args.out else default_calibration_file()
    save_calibration(model, out)
    for run in runs:
        if run.left_out is not None:
            print(
                f"left out: ball {run.ball} aimed {math.degrees(run.case.aim):+.0f}° at "
                f"{run.contact_speed} m/s: {run.left_out}"
            )
    data = model.to_dict()
    low, high = map(math.degrees, model.directions(1.0))
    print(
        f"{out}: {len(model.kicks)} kicks, {model.min_speed}..{model.max_speed} m/s, "
        f"{data['min_distance']:.2f}..{data['max_distance']:.2f} m at the reference ball, "
        f"residual RMS {data['residual_rms']:.3f} m, max {data['residual_max']:.3f} m "
        f"({100 * data['relative_residual_max']:.0f} % of its distance); directions "
        f"{low:+.1f}..{high:+.1f}° at 1 m/s (right-kick frame), residual max "
        f"{data['direction_residual_max_deg']:.1f}°; {len(model.glancing)} glancing kicks left "
        "out"
    )
    return 0


def _workspace(args: argparse.Namespace) -> int:
    from dmp_kick.core.distance import CalibrationError, load_calibration
    from dmp_kick.core.primitive_io import load_primitive
    from dmp_kick.core.workspace_map import REASONS, SERVED, save_workspace_map
    from dmp_kick.progress import progress_bar
    from dmp_kick.resources import (
        default_calibration_file,
        default_primitive_file,
        default_workspace_file,
    )
    from dmp_kick.sim.workspace import map_workspace

    try:
        primitive = load_primitive(
            Path(args.primitive) if args.primitive else default_primitive_file()
        )
        calibration = load_calibration(
            Path(args.calibration) if args.calibration else default_calibration_file()
        )
    except (ValueError, CalibrationError) as error:
        raise CommandError(str(error)) from error
    if (why := calibration.holds_for(primitive)) is not None:
        raise CommandError(f"the distance calibration does not hold: {why} (dmp-kick calibrate)")
    bars: dict[str, object] = {}

    def progress(stage: str, done: int, total: int) -> None:
        if stage not in bars:
            bars[stage] = progress_bar(total, f"workspace: {stage}")
        bars[stage].update(1)  # type: ignore[attr-defined]
        if done == total:
            bars[stage].close()  # type: ignore[attr-defined]

    workspace, runs = map_workspace(primitive, calibration, workers=args.workers, progress=progress)
    out = Path(args.out) if args.out else default_workspace_file()
    save_workspace_map(workspace, out)
    failed = [run for run in runs if run.code != SERVED]
    print(f"{out}: {len(runs)} simulated kicks, {len(failed)} not served")
    for index, direction in enumerate(workspace.directions):
        codes = "".join("".join(rows) for rows in workspace.codes[index])
        why = ", ".join(
            f"{codes.count(code)} {REASONS[code].split(' (')[0]}"
            for code in REASONS
            if codes.count(code)
        )
        print(
            f"  {math.degrees(direction):+4.0f}°: {1e4 * workspace.served_area(index):5.0f} cm² "
            f"served per foot; refused: {why}"
        )
    print(f"  any direction: {1e4 * workspace.served_anywhere_area():.0f} cm² per foot")
    return 0


def _kick(args: argparse.Namespace) -> int:
    import json
    import os
    import time

    # Snapshots render offscreen; MuJoCo reads this once, at its first import.
    os.environ.setdefault("MUJOCO_GL", "egl")

    from dmp_kick.kick_session import (
        SessionError,
        SessionInterrupted,
        SessionOptions,
        format_summary,
        run_session,
    )

    out = Path(args.out) if args.out else Path("out") / time.strftime("kick-%Y%m%d-%H%M%S")
    options = SessionOptions(
        ball=(args.ball[0], args.ball[1]),
        target=None if args.target is None else (args.target[0], args.target[1]),
        method=args.method,
        kick_foot=args.kick_foot,
        out=out,
        demonstration=args.demonstration,
        figures=not args.no_figures,
        video=not args.no_video,
        bridge=args.bridge,
    )
    try:
        summary = run_session(options)
    except SessionError as error:
        raise CommandError(f"{error} (node logs in {out / 'logs'})") from error
    except SessionInterrupted as interrupt:
        print(f"dmp-kick kick: {interrupt}", file=sys.stderr)
        return interrupt.exit_code
    print(json.dumps(summary, indent=2) if args.json else format_summary(summary))
    # A completed run exits 0 whatever the kick did: the summary says whether it succeeded.
    return 0


def _render(args: argparse.Namespace) -> int:
    import os

    # MuJoCo picks its GL backend at its first import: headless EGL must be chosen before.
    os.environ.setdefault("MUJOCO_GL", "egl")
    from dmp_kick.bag.io import BagError
    from dmp_kick.report.video import VideoError, render_still, render_video

    if not 1.0 <= args.fps <= 120.0:
        raise CommandError(f"--fps must be within 1 .. 120, got {args.fps:g}")
    try:
        video = render_video(Path(args.bag), Path(args.out), args.fps)
        if args.still:
            print(f"{render_still(Path(args.bag), Path(args.still), args.still_at)}")
    except (BagError, VideoError) as error:
        raise CommandError(str(error)) from error
    print(f"{video.path}: {video.frames} frames at {video.fps:g} fps")
    return 0


def _eval(args: argparse.Namespace) -> int:
    import os

    # MuJoCo picks its GL backend at its first import: headless EGL must be chosen before.
    os.environ.setdefault("MUJOCO_GL", "egl")
    from dmp_kick.report.evaluation import DEFAULT_WORKERS, METHODS, run_evaluation

    if args.workers < 1:
        raise CommandError(f"--workers must be at least 1, got {args.workers}")
    if args.randomize is not None and args.randomize < 0:
        raise CommandError(f"--randomize must be at least 0, got {args.randomize}")
    if args.study:
        return _robustness_study(args)
    command = "dmp-kick eval" + " --quick" * args.quick
    command += f" --out {args.out}" if args.out != "docs" else ""
    command += f" --workers {args.workers}" if args.workers != DEFAULT_WORKERS else ""
    methods = args.method or list(METHODS)
    command += "".join(f" --method {m}" for m in args.method or ())
    command += f" --randomize {args.randomize}" if args.randomize is not None else ""
    command += f" --seed {args.seed}" if args.seed != 1 else ""
    evaluation = run_evaluation(
        Path(args.out),
        args.quick,
        args.workers,
        command,
        methods=methods,
        randomize=args.randomize,
        seed=args.seed,
        address=args.ray,
    )
    for method, rate in evaluation.method_rates.items():
        print(f"{method}: {rate['success']}/{rate['kicks']} successful kicks")
    print(f"{Path(args.out) / 'EVALUATION.md'} written in {evaluation.meta['runtime_s']:.0f} s")
    return 0


def _robustness_study(args: argparse.Namespace) -> int:
    """``dmp-kick eval --study``: the robustness study alone, full size unless told."""
    import dataclasses

    from dmp_kick.report.evaluation import study_meta
    from dmp_kick.report.robustness import FULL_STUDY, run_study, write_study

    config = FULL_STUDY
    if args.randomize is not None:
        config = dataclasses.replace(config, randomized=args.randomize)
    config = dataclasses.replace(config, seed=args.seed)
    out = Path(args.out if args.out != "docs" else "docs/robustness")
    stream = Path(args.stream or f"out/robustness/seed{config.seed}.jsonl")
    command = f"dmp-kick eval --study --seed {config.seed}"
    command += f" --randomize {args.randomize}" if args.randomize is not None else ""
    meta = study_meta(command)
    study = run_study(config, stream, workers=args.workers, address=args.ray, resume=args.resume)
    study.meta |= meta
    summary = write_study(study, out, "Robustness study", command)
    for name, entry in summary["parts"].items():
        print(f"{name}: {entry['success']}/{entry['kicks']} successful kicks")
    print(f"{out / 'ROBUSTNESS.md'} written; kicks streamed to {stream}")
    return 0


def _rerun(args: argparse.Namespace) -> int:
    from dmp_kick.report.robustness import find_row, read_stream, rerun

    _, rows = read_stream(Path(args.file))
    try:
        row = find_row(rows, args.kick)
    except ValueError as error:
        raise CommandError(str(error)) from error
    again = rerun(row)
    same = again["success"] == row["success"] and again["outcome"] == row["outcome"]
    result = {
        "key": row["key"],
        "trial": row["trial"],
        "recorded": {"success": row["success"], "outcome": row["outcome"]},
        "rerun": {"success": again["success"], "outcome": again["outcome"]},
        "reproduced": same,
    }
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print(f"{row['key']}: recorded success {row['success']}, rerun success {again['success']}")
        print("missed: " + (", ".join(_missed(again)) or "nothing"))
        print("reproduced exactly" if same else "NOT reproduced: the outcome differs")
    return 0 if same else 1


def _missed(row: dict) -> list[str]:
    from dmp_kick.report.robustness import misses

    return [] if row["success"] else misses(row)


def _bench(args: argparse.Namespace) -> int:
    from dmp_kick.bench import BenchError, BenchOptions, run_benchmarks

    command = "dmp-kick bench" + " --smoke" * args.smoke
    command += f" --out {args.out}" if args.out != "docs/BENCHMARKS.md" else ""
    try:
        sections = run_benchmarks(BenchOptions(Path(args.out), args.smoke, command))
    except BenchError as error:
        raise CommandError(str(error)) from error
    for check in (check for section in sections for check in section.checks):
        print(f"{check.verdict:>12}  {check.item}: {check.measured} (target {check.target})")
    print(f"{args.out} written")
    return 0


def _lola_sim(args: argparse.Namespace) -> int:
    from dmp_kick.model.nao_table import LOLA_CYCLE
    from dmp_kick.nodes.sim import main as sim_main

    if args.speed < 0.0 or (args.speed == 0.0 and not args.lockstep):
        raise CommandError("--speed must be > 0, or 0 (unpaced) with --lockstep")
    # The sim node in mode lola; its other parameters keep their defaults (config/sim.yaml).
    parameters = {
        "mode": "lola",
        "control_period": LOLA_CYCLE,
        "lola_socket": args.socket,
        "lola_speed": args.speed,
        "lola_lockstep": "true" if args.lockstep else "false",
    }
    ros_args = ["--ros-args"]
    for name, value in parameters.items():
        ros_args += ["-p", f"{name}:={value}"]
    return sim_main(ros_args)


def build_parser() -> argparse.ArgumentParser:
    from dmp_kick.core.pelvis import METHODS as PELVIS_METHODS

    parser = argparse.ArgumentParser(
        prog="dmp-kick",
        description="NAO kick from one demonstration: DMP foot, ZMP pelvis, IK, MuJoCo.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    export = commands.add_parser(
        "export-model", help="write the generated nao.urdf and nao.xml (MJCF scene) into DIR"
    )
    export.add_argument("directory", metavar="DIR")
    export.set_defaults(handler=_export_model)

    demo = commands.add_parser(
        "make-demo", help="write the synthesised kick demonstrations as rosbag2 bags"
    )
    demo.add_argument("--out", default="data/demonstrations", metavar="DIR")
    demo.add_argument("--style", action="append", help="kick style (default: all)")
    demo.add_argument("--rate", type=float, default=200.0, help="sample rate, Hz")
    demo.set_defaults(handler=_make_demo)

    learn = commands.add_parser("learn", help="learn a kick primitive from demonstration bags")
    learn.add_argument("bags", nargs="+", metavar="BAG")
    learn.add_argument("--out", default="data/primitives/kick.yaml", metavar="FILE")
    learn.add_argument("--bases", type=int, default=50, help="basis functions per dimension")
    learn.set_defaults(handler=_learn)

    recover = commands.add_parser(
        "recover-bag",
        help="copy the complete chunks of a killed mcap recording into a new, closed bag",
    )
    recover.add_argument("source", metavar="IN", help="bag directory or .mcap file")
    recover.add_argument("target", metavar="OUT", help="new bag directory (must not exist)")
    recover.set_defaults(handler=_recover_bag)

    plan = commands.add_parser("plan", help="plan a kick for a ball (base_footprint, m)")
    plan.add_argument("--ball", nargs=2, type=float, required=True, metavar=("X", "Y"))
    plan.add_argument("--method", default="qp", choices=PELVIS_METHODS, help="pelvis method")
    plan.add_argument("--kick-foot", default="auto", choices=("auto", "left", "right"))
    plan.add_argument("--primitive", metavar="FILE", help="primitive YAML (default: shipped)")
    plan.add_argument(
        "--target",
        nargs=2,
        type=float,
        metavar=("TX", "TY"),
        help="where the ball should come to rest (base_footprint, m; default: straight ahead)",
    )
    plan.add_argument(
        "--calibration", metavar="FILE", help="distance calibration (default: shipped)"
    )
    plan.add_argument("--workspace", metavar="FILE", help="workspace map (default: shipped)")
    plan.add_argument("--json", action="store_true", help="print the whole plan as JSON")
    plan.set_defaults(handler=_plan)

    kick = commands.add_parser(
        "kick", help="run the whole pipeline as node processes and kick a ball in MuJoCo"
    )
    kick.add_argument("--ball", nargs=2, type=float, default=(0.17, -0.05), metavar=("X", "Y"))
    kick.add_argument(
        "--target",
        nargs=2,
        type=float,
        metavar=("TX", "TY"),
        help="where the ball should come to rest (base_footprint, m; default: straight ahead)",
    )
    kick.add_argument("--method", default="qp", choices=PELVIS_METHODS, help="pelvis method")
    kick.add_argument("--kick-foot", default="auto", choices=("auto", "left", "right"))
    kick.add_argument("--demonstration", default="power", help="shipped demonstration to learn")
    kick.add_argument("--out", metavar="DIR", help="output folder (default out/kick-<time>)")
    kick.add_argument("--json", action="store_true", help="print the summary as JSON")
    kick.add_argument("--no-figures", action="store_true", help="skip plots and snapshots")
    kick.add_argument("--no-video", action="store_true", help="skip the MP4 of the run")
    kick.add_argument(
        "--bridge",
        default="sim",
        choices=("sim", "lola"),
        help="execute through sim_bridge, or through lola_bridge and the sim's LoLA socket",
    )
    kick.set_defaults(handler=_kick)

    render = commands.add_parser(
        "render", help="render a recorded run's bag to an MP4 (support polygon, ZMP and CoP drawn)"
    )
    render.add_argument("bag", metavar="BAG")
    render.add_argument("--out", required=True, metavar="FILE", help="MP4 file to write")
    render.add_argument("--fps", type=float, default=25.0, help="frames per simulated second")
    render.add_argument("--still", metavar="PNG", help="also write one frame as a PNG")
    render.add_argument(
        "--still-at", type=float, default=1.5, metavar="S", help="its time, s into the video"
    )
    render.set_defaults(handler=_render)

    lola = commands.add_parser(
        "lola-sim",
        help="serve the NAO's LoLA socket protocol from the MuJoCo NAO (for lola_bridge)",
    )
    lola.add_argument("--socket", default="/tmp/robocup", metavar="PATH", help="Unix socket path")
    lola.add_argument(
        "--speed", type=float, default=1.0, help="cycles per 12 ms of wall time (1: real time)"
    )
    lola.add_argument(
        "--lockstep", action="store_true", help="wait for every command (reproducible runs)"
    )
    lola.set_defaults(handler=_lola_sim)

    calibration = commands.add_parser(
        "calibrate",
        help="fit the kick distance model from simulated kicks (data/calibration/...)",
    )
    calibration.add_argument(
        "--primitive", metavar="FILE", help="primitive YAML (default: shipped)"
    )
    calibration.add_argument("--out", metavar="FILE", help="calibration file (default: shipped)")
    calibration.add_argument("--workers", type=int, default=2, help="worker processes")
    calibration.set_defaults(handler=_calibrate)

    workspace = commands.add_parser(
        "workspace",
        help="map where the kick is served, by ball place and direction (data/workspace/...)",
    )
    workspace.add_argument("--primitive", metavar="FILE", help="primitive YAML (default: shipped)")
    workspace.add_argument(
        "--calibration", metavar="FILE", help="distance calibration (default: shipped)"
    )
    workspace.add_argument("--out", metavar="FILE", help="workspace map file (default: shipped)")
    workspace.add_argument("--workers", type=int, default=2, help="worker processes")
    workspace.set_defaults(handler=_workspace)

    evaluate = commands.add_parser(
        "eval", help="kick a workspace grid in MuJoCo; write EVALUATION.md, JSON and figures"
    )
    evaluate.add_argument("--quick", action="store_true", help="three balls only (for CI)")
    evaluate.add_argument("--out", default="docs", metavar="DIR", help="output folder")
    evaluate.add_argument("--workers", type=int, default=2, help="worker processes")
    evaluate.add_argument(
        "--method",
        action="append",
        choices=PELVIS_METHODS,
        help="a pelvis method of the grid (repeat for more; default: all; qp always runs)",
    )
    evaluate.add_argument(
        "--randomize",
        type=int,
        metavar="N",
        help="randomised-robot kicks of the robustness section (default: 200; with --study "
        "the full study's 2000)",
    )
    evaluate.add_argument("--seed", type=int, default=1, help="seed of every robustness sample")
    evaluate.add_argument(
        "--study",
        action="store_true",
        help="the full robustness study alone (docs/robustness/ROBUSTNESS.md)",
    )
    evaluate.add_argument(
        "--ray",
        metavar="ADDRESS",
        help="run the robustness kicks on a Ray cluster (auto, host:port, ray://host:port, or "
        "local to start one here); default: a local process pool",
    )
    evaluate.add_argument(
        "--stream", metavar="FILE", help="the study's kick stream (default out/robustness/)"
    )
    evaluate.add_argument(
        "--resume", action="store_true", help="continue an interrupted study's stream"
    )
    evaluate.set_defaults(handler=_eval)

    again = commands.add_parser(
        "rerun", help="rerun one recorded robustness kick alone (from its stream or failures)"
    )
    again.add_argument("file", metavar="FILE", help="a study's stream or failures.jsonl")
    again.add_argument("kick", metavar="KEY", help="the kick's key, or its index in the file")
    again.add_argument("--json", action="store_true", help="print the comparison as JSON")
    again.set_defaults(handler=_rerun)

    bench = commands.add_parser("bench", help="run the benchmarks; write docs/BENCHMARKS.md")
    bench.add_argument("--smoke", action="store_true", help="one tiny iteration each (for CI)")
    bench.add_argument("--out", default="docs/BENCHMARKS.md", metavar="FILE", help="report file")
    bench.set_defaults(handler=_bench)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        return handler(args)
    except CommandError as error:
        print(f"dmp-kick {args.command}: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
