"""``dmp-kick kick``: the whole pipeline as separate node processes, recorded and summarised.

What a launch file would do, done by hand (the PyPI ROS wheels have no launch): every node is
started as its own process with its ``config/<node>.yaml`` on a ROS domain of its own; the
shipped demonstration is replayed to the learner, the ball is placed in the simulator and its
pose published to the planner, the kick runs in lock-step simulation, the recorder records
every topic, and the bag is read back to measure the kick.
"""

from __future__ import annotations

import contextlib
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType
from typing import Any, TextIO

import numpy as np
import rclpy

from dmp_kick.nodes.parent import PARENT_PID_ENV
from dmp_kick.nodes.recorder import CLOSE_TIMEOUT
from dmp_kick.nodes.spin import TEARDOWN_TIMEOUT
from dmp_kick.resources import config_file
from dmp_kick.session_node import SessionError, drive_kick
from dmp_kick.sim.kick_run import KickRecord

NODES = ("sim", "sim_bridge", "ik", "planner", "learner", "recorder", "viz")
#: The bridge that executes the kick: sim_bridge over ROS, or lola_bridge over the LoLA socket
#: the sim serves in mode lola (the robot's protocol, 12 ms cycles).
BRIDGES = ("sim", "lola")
#: Nodes that read the simulation time from /clock. Not sim_bridge: it takes time from the state
#: stamps only, and a /clock subscription would add an executor wake to every lock-step period
#: (docs/BENCHMARKS.md measures the loop both ways).
SIM_TIME_NODES = ("planner",)


class SessionInterrupted(KeyboardInterrupt):
    """SIGINT (Ctrl-C) or SIGTERM ended the session; its nodes were stopped first."""

    def __init__(self, signum: int, bag: Path | None) -> None:
        self.signum, self.bag = signum, bag
        closed = f"the bag closed: {bag}" if bag is not None else "no bag had been recorded"
        super().__init__(
            f"interrupted ({signal.Signals(signum).name}): every node stopped, {closed}"
        )

    @property
    def exit_code(self) -> int:
        """What a shell reports for a process ended by the signal: 130 for SIGINT."""
        return 128 + self.signum


class _Signal(BaseException):
    """Raised in the main thread by a SIGINT or SIGTERM handler while a session runs."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


@contextlib.contextmanager
def _signals(handler: Callable[[int, FrameType | None], None]) -> Iterator[None]:
    """SIGINT and SIGTERM go to ``handler`` while the block runs (if this is the main thread:
    the only one Python runs signal handlers in)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for signum, old in previous.items():
            signal.signal(signum, old)


@dataclass
class SessionOptions:
    ball: tuple[float, float] = (0.17, -0.05)
    #: Where the ball should come to rest (base_footprint); None: the planner's straight
    #: default_distance.
    target: tuple[float, float] | None = None
    method: str = "qp"
    kick_foot: str = "auto"
    out: Path = Path("out/kick")
    demonstration: str = "power"
    domain_id: int | None = None
    step_timeout: float = 60.0  # wall s allowed for each step
    roll_time: float = 12.0  # sim s after the kick for the ball to stop (5 m roll about 6 s)
    figures: bool = True
    video: bool = True
    progress: TextIO = sys.stderr
    bridge: str = "sim"
    #: The distance calibration the planner uses: set by the session (``ensure_calibration``).
    calibration_file: str = ""

    @property
    def bridge_node(self) -> str:
        return f"{self.bridge}_bridge"


@dataclass
class NodeProcess:
    name: str
    process: subprocess.Popen
    log: Path


@dataclass
class Session:
    options: SessionOptions
    env: dict[str, str]
    processes: list[NodeProcess] = field(default_factory=list)
    #: The SIGINT/SIGTERM that stopped the session, once one came.
    signum: int | None = None

    def on_signal(self, signum: int, _frame: FrameType | None) -> None:
        """The session's signal handler: it stops whatever the main thread is doing."""
        self.signum = signum
        raise _Signal(signum)

    def raise_if_signalled(self) -> None:
        """Raise the signal's stop again if one came: its exception raised inside rclpy's
        conversion of a taken message comes out of ``spin_once`` as pybind11's RuntimeError
        ("Unable to convert call argument"), and the stop would be lost (1 of 5 Ctrl-C runs
        beside three busy loops ended with exit code 1 and that traceback)."""
        if self.signum is not None:
            raise _Signal(self.signum)

    def start(self, name: str, *parameters: str, node_name: str | None = None) -> NodeProcess:
        """Start node module ``name`` with its config file, ``parameters`` (``key:=value``)
        and, if given, another node name (parameters given here apply whatever the name)."""
        args = [sys.executable, "-m", f"dmp_kick.nodes.{name}", "--ros-args"]
        args += ["--params-file", str(config_file(name))]
        if node_name is not None:
            args += ["-r", f"__node:={node_name}"]
        for parameter in (*parameters, *(["use_sim_time:=true"] if name in SIM_TIME_NODES else [])):
            args += ["-p", parameter]
        log = self.options.out / "logs" / f"{name}.log"
        log.parent.mkdir(parents=True, exist_ok=True)
        with log.open("w") as handle:
            process = subprocess.Popen(args, env=self.env, stdout=handle, stderr=subprocess.STDOUT)
        node = NodeProcess(name, process, log)
        self.processes.append(node)
        return node

    def check_alive(self) -> None:
        for node in self.processes:
            if node.process.poll() is not None:
                tail = node.log.read_text(errors="replace").strip().splitlines()[-5:]
                raise SessionError(
                    f"node {node.name} exited with {node.process.returncode}: " + " | ".join(tail)
                )

    def stop(self, name: str | None = None, timeout: float = TEARDOWN_TIMEOUT) -> None:
        """SIGINT (what Ctrl-C in a launch does), then SIGKILL for one that hangs (a node
        ends itself once its teardown takes longer than that, nodes/spin.py)."""
        for node in [n for n in self.processes if name in (None, n.name)]:
            if node.process.poll() is None:
                node.process.send_signal(signal.SIGINT)
        for node in [n for n in self.processes if name in (None, n.name)]:
            try:
                node.process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                node.process.kill()
                node.process.wait()


def session_domain_id() -> int:
    """The caller's ROS_DOMAIN_ID if it set one (a test run's own domain), else a random one
    of 1..100 so that sessions started side by side do not see each other."""
    if (chosen := os.environ.get("ROS_DOMAIN_ID", "")).isdigit():
        return int(chosen)
    return random.SystemRandom().randint(1, 100)


def _progress(options: SessionOptions, step: int, total: int, text: str) -> None:
    print(f"[{step}/{total}] {text}", file=options.progress, flush=True)


def run_session(options: SessionOptions) -> dict[str, Any]:
    """Run one kick end to end; returns the summary (also written to OUT/summary.json)."""
    options.out = Path(options.out)
    if (options.out / "bag").exists():
        raise SessionError(f"{options.out / 'bag'} exists; choose another --out")
    options.out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(
        options.domain_id if options.domain_id is not None else session_domain_id()
    )
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    # Every node exits on its own if this process dies without stopping it (nodes/parent.py).
    env[PARENT_PID_ENV] = str(os.getpid())
    # The orchestrating node below lives in this process: same domain as the nodes.
    os.environ.update({k: env[k] for k in ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE")})
    if options.bridge not in BRIDGES:
        raise SessionError(f"bridge must be one of {BRIDGES}, got {options.bridge!r}")
    session = Session(options, env)
    try:
        with _signals(session.on_signal):
            return _run(session, options)
    except _Signal as stop:
        bag = options.out / "bag"
        raise SessionInterrupted(
            stop.signum, bag if (bag / "metadata.yaml").is_file() else None
        ) from None


def _run(session: Session, options: SessionOptions) -> dict[str, Any]:
    env, total = session.env, 7
    interrupted = False
    nodes = [n if n != "sim_bridge" else options.bridge_node for n in NODES]
    try:
        _progress(options, 1, total, f"starting {', '.join(nodes)} (domain {env['ROS_DOMAIN_ID']})")
        # The transforms in the bag follow the simulation's own joints (their stamps are the
        # torso pose's), also beside lola_bridge's /joint_states.
        session.start(
            "recorder",
            f"bag_path:={options.out / 'bag'}",
            f"joint_states_topic:={_joint_topic(options)}",
        )
        session.start("viz")
        if options.bridge == "lola":
            # A socket path of its own (a Unix socket path has at most 107 bytes, --out may not).
            socket = (
                Path(tempfile.gettempdir()) / f"dmp-kick-lola-{env['ROS_DOMAIN_ID']}-{os.getpid()}"
            )
            lola = (f"lola_socket:={socket}", "lola_lockstep:=true")
            session.start("sim", "mode:=lola", "control_period:=0.012", "lola_speed:=0.0", *lola)
            # LoLA states carry no stamp: the bridge takes ROS time from the sim's /clock.
            # In lock-step the world waits for the bridge, and the bridge for the world: a
            # state that is late because the machine is busy is no fault of the robot's.
            session.start("lola_bridge", lola[0], "use_sim_time:=true", "state_timeout:=5.0")
        else:
            # As fast as the loop goes: the sim's default is real time.
            session.start("sim", "max_real_time_factor:=0.0")
            session.start("sim_bridge")
        session.start("ik")
        options.calibration_file = str(ensure_calibration(options))
        session.start(
            "planner",
            f"method:={options.method}",
            f"kick_foot:={options.kick_foot}",
            f"calibration_file:={options.calibration_file}",
        )
        session.start("learner", f"output_file:={options.out / 'primitive.yaml'}")
        result = drive_kick(
            session, options, lambda step, text: _progress(options, step, total, text)
        )
    except _Signal:
        interrupted = True
        raise
    finally:
        # A second Ctrl-C while the nodes stop is ignored: the stop runs to its end.
        with _signals(lambda signum, _: None):
            # If the signal came in the middle of drive_kick's own clean-up.
            rclpy.try_shutdown()
            session.stop("player")
            if not interrupted:
                text = "closing the bag (recorder SIGINT) and stopping the nodes"
                _progress(options, 6, total, text)
            session.stop("recorder", timeout=CLOSE_TIMEOUT)
            session.stop()
    video = ", rendering its video" if options.video else ""
    _progress(options, 7, total, f"measuring the kick from the bag{video}")
    summary = summarise(options, result)
    (options.out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def summarise(options: SessionOptions, result: dict[str, Any]) -> dict[str, Any]:
    from dmp_kick.bag.kick_analysis import KickReference, kick_record_from_bag
    from dmp_kick.sim.kick_run import kick_outcome

    reference = KickReference(result["kick_side"], np.array(result["contact_point"]))
    record = kick_record_from_bag(
        options.out / "bag",
        result["kick_side"],
        result["start_ns"],
        result["duration"],
        joint_topic=_joint_topic(options),
    )
    outcome = kick_outcome(record, reference)
    plan = result["plan"]
    rest = record.ball[-1][:2]
    requested = np.asarray(plan.predicted_rest) - np.asarray(options.ball)
    summary = {
        "ball_target": list(options.ball),
        "target": None if options.target is None else list(options.target),
        "method": options.method,
        "kick_side": result["kick_side"],
        "contact_velocity": plan.contact_velocity.tolist(),
        "contact_speed_m_s": plan.contact_speed,
        "predicted_rest": plan.predicted_rest.tolist(),
        "requested_distance_m": float(np.hypot(*requested)),
        "requested_direction_deg": float(np.degrees(plan.direction)),
        "measured_rest": [float(rest[0]), float(rest[1])],
        "distance_error_m": float(outcome.ball_travel - np.hypot(*requested)),
        "direction_error_deg": float(np.degrees(outcome.ball_direction - plan.direction)),
        "foot_ball_error_mm": 1000 * outcome.foot_ball_error,
        "kick_distance_m": outcome.ball_travel,
        "kick_direction_deg": float(np.degrees(outcome.ball_direction)),
        "fell": outcome.fell,
        "min_zmp_margin_mm": 1000 * outcome.min_cop_margin,
        "zmp_share_inside": outcome.cop_share_inside,
        "max_sole_tilt_deg": float(np.degrees(outcome.max_sole_tilt)),
        "servo_saturation": outcome.servo_saturation,
        "saturated_servo": outcome.saturated_servo,
        "planning_time_ms": 1000 * result["planning_time"],
        "success": bool(outcome.success),
        "bridge": options.bridge_node,
        "bag": str(options.out / "bag"),
    }
    if options.figures:
        summary["figures"] = write_figures(options, result, record)
    if options.video:
        from dmp_kick.report.video import render_video

        summary["video"] = str(render_video(options.out / "bag", options.out / "kick.mp4").path)
    return summary


def write_figures(options: SessionOptions, result: dict[str, Any], record: KickRecord) -> list[str]:
    """Fig. 2/4-style plots of the plan, the ZMP against the measured CoP, and Fig. 3-style
    snapshots rendered offscreen from the recorded states of the bag."""
    import mujoco

    from dmp_kick.bag.kick_analysis import RecordedRun
    from dmp_kick.model import load_mujoco_model
    from dmp_kick.report.figures import plot_fig2, plot_fig4, plot_zmp
    from dmp_kick.report.snapshots import render_snapshots, snapshot_times

    plan, primitive = result["plan"], result["primitive"]
    label = f"ball ({options.ball[0]:.3f}, {options.ball[1]:.3f})"
    paths = [
        plot_fig2([plan], primitive, options.out / "fig2.png", [label]),
        plot_fig4([plan], options.out / "fig4.png", [label]),
        plot_zmp(plan, record, options.out / "zmp.png"),
    ]
    run = RecordedRun.read(options.out / "bag", result["start_ns"], _joint_topic(options))
    model = load_mujoco_model()
    data = mujoco.MjData(model)
    frames, labels = [], []
    for t in snapshot_times(plan):
        index = min(
            int(np.searchsorted(run.stamps, result["start_ns"] + t * 1e9)), len(run.stamps) - 1
        )
        run.set_qpos(model, data, run.stamps[index])
        frames.append(data.qpos.copy())
        labels.append(f"t = {t:.2f} s")
    paths.append(render_snapshots(frames, model, options.out / "fig3.png", labels=labels))
    return [str(p) for p in paths]


def ensure_calibration(options: SessionOptions) -> Path:
    """The distance calibration the planner is to use: the shipped one if it holds for the
    primitive of the session's demonstration and the simulator's floor, else one refitted
    now (``dmp-kick calibrate``'s kicks) and written into the session's folder."""
    from dmp_kick.bag.demonstration import read_demonstration_bag
    from dmp_kick.core.distance import CalibrationError, load_calibration, save_calibration
    from dmp_kick.core.primitive import learn_primitive
    from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS
    from dmp_kick.resources import default_calibration_file, demonstration_bag
    from dmp_kick.sim.calibration import calibrate, floor_of

    primitive = learn_primitive([read_demonstration_bag(demonstration_bag(options.demonstration))])
    shipped = default_calibration_file()
    try:
        why = load_calibration(shipped).holds_for(primitive, floor_of(DEFAULT_SIM_PARAMETERS))
    except CalibrationError as error:
        why = str(error)
    if why is None:
        return shipped
    print(
        f"the shipped distance calibration does not hold ({why}); refitting it"
        " (about three minutes)",
        file=options.progress,
        flush=True,
    )
    model, _ = calibrate(primitive, workers=2)
    return save_calibration(model, options.out / "calibration.yaml")


def _joint_topic(options: SessionOptions) -> str:
    """Where the bag has the simulation's joints: /joint_states, or its truth beside LoLA's."""
    from dmp_kick.bag.kick_analysis import TRUTH_JOINT_TOPIC

    return TRUTH_JOINT_TOPIC if options.bridge == "lola" else "/joint_states"


def format_summary(summary: dict[str, Any]) -> str:
    lines = [
        f"ball target        ({summary['ball_target'][0]:.3f}, {summary['ball_target'][1]:.3f}) m,"
        f" {summary['kick_side']} foot, method {summary['method']}",
        f"requested          {summary['requested_distance_m']:.2f} m at"
        f" {summary['requested_direction_deg']:+.1f}°"
        f" ({'target' if summary['target'] else 'no target: the default distance'});"
        f" contact at {summary['contact_speed_m_s']:.2f} m/s",
        f"foot–ball error    {summary['foot_ball_error_mm']:.1f} mm",
        f"kick distance      {summary['kick_distance_m']:.2f} m"
        f" (direction {summary['kick_direction_deg']:+.1f}°); error"
        f" {summary['distance_error_m']:+.2f} m, {summary['direction_error_deg']:+.1f}°",
        f"fell               {'yes' if summary['fell'] else 'no'}",
        f"min ZMP margin     {summary['min_zmp_margin_mm']:.1f} mm (measured CoP, single support;"
        f" {100 * summary['zmp_share_inside']:.1f} % of samples ≥ 5 mm inside)",
        f"support sole tilt  {summary['max_sole_tilt_deg']:.2f}° max",
        f"servo at its limit {summary['saturated_servo'] or 'none'}"
        f" for {100 * summary['servo_saturation']:.0f} % of the kick",
        f"planning time      {summary['planning_time_ms']:.1f} ms",
        f"success            {'yes' if summary['success'] else 'no'}",
        f"bag                {summary['bag']}",
        *([f"video              {summary['video']}"] if "video" in summary else []),
    ]
    return "\n".join(lines)
